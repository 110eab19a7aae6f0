#include "figures.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "sim/atomic_file.hpp"

namespace herdsim::app {
namespace {

// A per-size x method series of one score: "size mean std min max" blocks, one per method.
std::string seriesData(const std::vector<StandaloneRow>& rows, double (*get)(const StandaloneRow&),
                       std::vector<std::string>& methods, std::vector<int>& sizes) {
  sizes.clear();
  methods.clear();
  for (const StandaloneRow& r : rows) {
    const std::string m(flockid::methodName(r.method));
    if (std::find(methods.begin(), methods.end(), m) == methods.end()) methods.push_back(m);
    if (std::find(sizes.begin(), sizes.end(), r.size) == sizes.end()) sizes.push_back(r.size);
  }
  std::ostringstream out;
  out.precision(8);
  for (const std::string& m : methods) {
    out << "# " << m << "\n";
    for (std::size_t s = 0; s < sizes.size(); ++s) {
      std::vector<double> values;
      for (const StandaloneRow& r : rows) {
        if (r.size == sizes[s] && flockid::methodName(r.method) == m) values.push_back(get(r));
      }
      const Spread sp = spreadOf(values);
      out << s << ' ' << sizes[s] << ' ' << sp.mean << ' ' << sp.std << ' ' << sp.min << ' ' << sp.max << "\n";
    }
    out << "\n\n";
  }
  return out.str();
}

std::string seriesPlot(const std::string& png, const std::string& title, const std::string& ylabel,
                       const std::string& data, const std::vector<std::string>& methods,
                       const std::vector<int>& sizes, bool log_y) {
  std::ostringstream gp;
  gp << "set xtics (";
  for (std::size_t s = 0; s < sizes.size(); ++s) {
    gp << (s ? ", " : "") << '"' << sizes[s] << 'x' << sizes[s] << "\" " << s;
  }
  gp << ")\n";
  gp << "set output '" << png << "'\n"
     << "set title '" << title << "'\n"
     << "set xlabel 'workspace (cells)'\nset ylabel '" << ylabel << "'\n"
     << (log_y ? "set logscale y\n" : "unset logscale y\n")
     << "set key outside right\nset grid ytics\nset offsets 0.3, 0.3, 0, 0\n"
     << "plot ";
  const double width = 0.6;
  for (std::size_t i = 0; i < methods.size(); ++i) {
    // Series side by side within each size, so error bars do not hide each other.
    const double shift = methods.size() > 1 ? -width / 2 + width * static_cast<double>(i) / double(methods.size() - 1) : 0.0;
    gp << (i ? ", " : "") << "'" << data << "' index " << i << " using ($1+" << shift
       << "):3:4 with yerrorlines title '" << methods[i] << "'";
  }
  gp << "\n";
  return gp.str();
}

bool runGnuplot(const std::filesystem::path& gnuplot, const std::filesystem::path& script,
                const std::filesystem::path& dir, std::string& note) {
  const pid_t pid = ::fork();
  if (pid < 0) {
    note = "fork failed";
    return false;
  }
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) ::_exit(127);
    ::execl(gnuplot.c_str(), gnuplot.c_str(), script.filename().c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    note = "gnuplot failed (see " + script.string() + ")";
    return false;
  }
  return true;
}

}  // namespace

std::filesystem::path findGnuplot() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return {};
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::filesystem::path candidate = std::filesystem::path(dir) / "gnuplot";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

std::vector<Figure> makeFigures(const std::filesystem::path& dir, const std::filesystem::path& gnuplot,
                                const std::vector<StandaloneRow>& standalone,
                                const std::vector<RunComparison>& compare) {
  std::filesystem::create_directories(dir);
  std::vector<Figure> figures;
  std::ostringstream gp;
  gp << "set terminal pngcairo size 900,560 font 'DejaVu Sans,11'\n";
  std::vector<std::string> methods;
  std::vector<int> sizes;
  struct Series {
    const char* name;
    const char* title;
    const char* ylabel;
    const char* data;
    double (*get)(const StandaloneRow&);
    bool log_y;
  };
  const Series series[] = {
      {"fig6-flock-accuracy.png", "Fig. 6: flock identification accuracy (Eq. 1) per workspace",
       "flock accuracy (%)", "fig6.dat", [](const StandaloneRow& r) { return r.metrics.flock_accuracy; }, false},
      {"fig7-member-accuracy.png", "Fig. 7: member accuracy (Eq. 2) per workspace", "member accuracy (%)",
       "fig7.dat", [](const StandaloneRow& r) { return r.metrics.member_accuracy; }, false},
      {"fig8-time.png", "Fig. 8: time per labelling call per workspace", "time per call (us, log scale)",
       "fig8.dat", [](const StandaloneRow& r) { return r.time_us; }, true},
  };
  if (!standalone.empty()) {
    for (const Series& s : series) {
      sim::writeFileAtomic(dir / s.data, seriesData(standalone, s.get, methods, sizes));
      gp << seriesPlot(s.name, s.title, s.ylabel, s.data, methods, sizes, s.log_y);
      figures.push_back({s.name, s.title, false, ""});
    }
  }
  if (!compare.empty()) {
    // Fig. 9: 40x40 flock identification, standalone scene sets (grid) vs simulation.
    std::vector<double> scenes, replay, integrated;
    for (const StandaloneRow& r : standalone) {
      if (r.size == 40 && r.method == flockid::Method::Grid) scenes.push_back(r.metrics.flock_accuracy);
    }
    for (const RunComparison& c : compare) {
      replay.push_back(c.standalone.flock_identification);
      integrated.push_back(c.integrated.flock_identification);
    }
    std::ostringstream data;
    data.precision(8);
    int x = 0;
    auto bar = [&](const char* label, const std::vector<double>& v) {
      if (v.empty()) return;
      const Spread s = spreadOf(v);
      data << x++ << " \"" << label << "\" " << s.mean << ' ' << s.std << "\n";
    };
    bar("generated scenes (no simulation)", scenes);
    bar("replayed observations (no simulation)", replay);
    bar("inside the simulation", integrated);
    sim::writeFileAtomic(dir / "fig9.dat", data.str());
    gp << "set output 'fig9-with-without-simulation.png'\n"
       << "set title 'Fig. 9: flock identification with and without simulation'\n"
       << "unset logscale y\nset xlabel ''\nset ylabel 'flock identification (%)'\nset yrange [0:*]\n"
       << "set style fill solid 0.6 border -1\nset boxwidth 0.5\nset offsets 0.5, 0.5, 0, 0\nunset key\n"
       << "set xtics autofreq\nplot 'fig9.dat' using 1:3:xtic(2) with boxes, '' using 1:3:4 with yerrorbars lc rgb 'black'\n";
    figures.push_back({"fig9-with-without-simulation.png", "Fig. 9: flock identification with vs without simulation",
                       false, ""});
  }
  sim::writeFileAtomic(dir / "figures.gp", gp.str());
  std::string note;
  const bool drawn = !gnuplot.empty() && runGnuplot(gnuplot, dir / "figures.gp", dir, note);
  if (gnuplot.empty()) note = "gnuplot not found (install it with scripts/setup.sh --plots)";
  for (Figure& f : figures) {
    f.made = drawn && std::filesystem::exists(dir / f.name);
    if (!f.made) f.note = note.empty() ? "gnuplot wrote no file" : note;
  }
  return figures;
}

}  // namespace herdsim::app
