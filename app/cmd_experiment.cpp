// `herdsim experiment standalone|paper` and `herdsim compare`: the study's experiments.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "compare_runs.hpp"
#include "experiment_report.hpp"
#include "figures.hpp"
#include "scenario_input.hpp"
#include "sim/atomic_file.hpp"
#include "sim/scenario_loader.hpp"
#include "sim/stop_signals.hpp"
#include "standalone_experiment.hpp"

namespace herdsim::app {
namespace {

// Parses "6,10,20,40"; throws CLI::ValidationError naming the option.
std::vector<int> parseSizes(const std::string& text) {
  std::vector<int> sizes;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    std::size_t used = 0;
    int value = 0;
    try {
      value = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || value < 3) throw CLI::ValidationError("--sizes", "'" + item + "' is not a workspace side >= 3");
    sizes.push_back(value);
  }
  if (sizes.empty()) throw CLI::ValidationError("--sizes", "no sizes given");
  return sizes;
}

std::vector<flockid::Method> parseMethods(const std::string& text) {
  std::vector<flockid::Method> methods;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const auto method = flockid::parseMethod(item);
    if (!method) {
      throw CLI::ValidationError("--methods", "unknown method '" + item +
                                                  "' (grid, exact, compact-area, flock-blobs, perceived-centre)");
    }
    methods.push_back(*method);
  }
  if (methods.empty()) throw CLI::ValidationError("--methods", "no methods given");
  return methods;
}

struct StandaloneArgs {
  int sets = 10;
  std::string sizes = "6,10,20,40";
  std::string methods = "grid,exact,compact-area,flock-blobs,perceived-centre";
  std::uint64_t seed = 1;
  int repeats = 25;
  std::string out;
};

void addStandaloneOptions(CLI::App* cmd, StandaloneArgs& a) {
  cmd->add_option("--sets", a.sets, "Scene sets per workspace size")->check(CLI::Range(1, 100000));
  cmd->add_option("--sizes", a.sizes, "Workspace sides (cells), comma-separated");
  cmd->add_option("--methods", a.methods, "Methods, comma-separated");
  cmd->add_option("--seed", a.seed, "Seed of the scene generator");
  cmd->add_option("--repeats", a.repeats, "Timed calls per scene and method (median kept)")->check(CLI::Range(1, 100000));
}

StandaloneOptions standaloneOptions(const StandaloneArgs& a) {
  StandaloneOptions o;
  o.sets = a.sets;
  o.sizes = parseSizes(a.sizes);
  o.methods = parseMethods(a.methods);
  o.seed = a.seed;
  o.repeats = a.repeats;
  return o;
}

std::string standaloneCommand(const StandaloneOptions& o, const std::filesystem::path& out) {
  std::ostringstream c;
  c << "herdsim experiment standalone --sets " << o.sets << " --sizes ";
  for (std::size_t i = 0; i < o.sizes.size(); ++i) c << (i ? "," : "") << o.sizes[i];
  c << " --methods ";
  for (std::size_t i = 0; i < o.methods.size(); ++i) c << (i ? "," : "") << flockid::methodName(o.methods[i]);
  c << " --seed " << o.seed << " --repeats " << o.repeats << " --out " << out.string();
  return c.str();
}

// Writes the standalone CSVs; returns the rows.
std::vector<StandaloneRow> standaloneExperiment(const StandaloneOptions& o, const std::filesystem::path& out) {
  std::filesystem::create_directories(out);
  std::vector<StandaloneRow> rows = runStandalone(o);
  sim::writeFileAtomic(out / "standalone.csv", standaloneCsv(rows));
  sim::writeFileAtomic(out / "standalone-summary.csv", standaloneSummaryCsv(rows));
  return rows;
}

void finishReport(ReportInput& report, const std::filesystem::path& out, double seconds) {
  const std::filesystem::path gnuplot = findGnuplot();
  report.figures = makeFigures(out / "figures", gnuplot, report.standalone, report.compare);
  report.wall_seconds = seconds;
  sim::writeFileAtomic(out / "report.md", experimentReport(report));
  for (const Figure& f : report.figures) {
    if (!f.made) std::fprintf(stderr, "herdsim: figure %s skipped: %s\n", f.name.c_str(), f.note.c_str());
  }
  std::printf("report: %s\n", (out / "report.md").string().c_str());
}

// The bundled scenario `name`, from the working directory or the source tree.
std::string bundledScenario(const std::string& name) {
  const std::filesystem::path local = std::filesystem::path("scenarios") / name;
  if (std::filesystem::exists(local)) return local.string();
  const std::filesystem::path source = std::filesystem::path(HERDSIM_SOURCE_DIR) / "scenarios" / name;
  return std::filesystem::exists(source) ? source.string() : local.string();
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

void registerExperiment(CLI::App& app, int& exit_code) {
  auto* experiment = app.add_subcommand("experiment", "Rerun the study's experiments (tables, figures, report)");
  experiment->require_subcommand(1);

  auto standalone = std::make_shared<StandaloneArgs>();
  standalone->out = "runs/experiment-standalone";
  auto* sa = experiment->add_subcommand("standalone", "Flock identification on generated scene sets, every method");
  addStandaloneOptions(sa, *standalone);
  sa->add_option("--out", standalone->out, "Output folder");
  sa->callback([standalone, &exit_code] {
    const auto start = std::chrono::steady_clock::now();
    const StandaloneOptions o = standaloneOptions(*standalone);
    const std::filesystem::path out = standalone->out;
    ReportInput report;
    report.version = HERDSIM_VERSION;
    report.standalone_options = o;
    report.standalone = standaloneExperiment(o, out);
    report.commands.push_back(standaloneCommand(o, out));
    std::printf("standalone: %zu rows in %s\n", report.standalone.size(), (out / "standalone.csv").string().c_str());
    finishReport(report, out, secondsSince(start));
    exit_code = 0;
  });

  struct PaperArgs {
    StandaloneArgs standalone;
    int runs = 10;
    std::string scenario;
    std::string out = "runs/experiment-paper";
    bool quiet = false;
  };
  auto paper = std::make_shared<PaperArgs>();
  auto* pa = experiment->add_subcommand("paper", "The study's setup: standalone over 6..40 workspaces, compare on paper-40x40");
  addStandaloneOptions(pa, paper->standalone);
  pa->add_option("--runs", paper->runs, "Runs (seeds) of the comparison")->check(CLI::Range(1, 100000));
  pa->add_option("--scenario", paper->scenario, "Scenario of the comparison (default: scenarios/paper-40x40.yaml)");
  pa->add_option("--out", paper->out, "Output folder");
  pa->add_flag("--quiet,-q", paper->quiet, "No progress lines");
  pa->callback([paper, &exit_code] {
    const auto start = std::chrono::steady_clock::now();
    const StandaloneOptions o = standaloneOptions(paper->standalone);
    const std::filesystem::path out = paper->out;
    const std::string scenario_file = paper->scenario.empty() ? bundledScenario("paper-40x40.yaml") : paper->scenario;
    const auto loaded = loadScenarioOrReport(scenario_file, {});
    if (!loaded) {
      exit_code = 1;
      return;
    }
    const sim::Scenario& scenario = loaded->scenario;
    ReportInput report;
    report.version = HERDSIM_VERSION;
    report.standalone_options = o;
    report.standalone = standaloneExperiment(o, out);
    sim::StopSignals signals;
    CompareOptions c;
    c.runs = paper->runs;
    c.out_dir = out;
    c.version = HERDSIM_VERSION;
    c.quiet = paper->quiet;
    c.stop = &signals.flag();
    report.compare = compareRuns(scenario, c);
    report.compare_scenario = scenario_file;
    report.commands.push_back("herdsim experiment paper --sets " + std::to_string(o.sets) + " --seed " +
                              std::to_string(o.seed) + " --runs " + std::to_string(paper->runs) + " --scenario " +
                              scenario_file + " --out " + out.string());
    report.commands.push_back("# which runs: " + standaloneCommand(o, out));
    report.commands.push_back("# and: herdsim compare " + scenario_file + " --runs " + std::to_string(paper->runs) +
                              " --out " + out.string());
    std::printf("%s", compareTable(report.compare, false).c_str());
    finishReport(report, out, secondsSince(start));
    std::int64_t mismatches = 0;
    for (const RunComparison& r : report.compare) mismatches += r.mismatches;
    exit_code = signals.flag().load() != 0 ? 128 + signals.flag().load() : (mismatches != 0 ? 3 : 0);
  });

  struct CompareArgs {
    std::string file;
    int runs = 10;
    std::string out;
    std::string seed;
    std::vector<std::string> sets;
    bool quiet = false;
  };
  auto compare = std::make_shared<CompareArgs>();
  auto* cmp = app.add_subcommand("compare", "Integrated vs standalone labelling on a scenario (Table II)");
  cmp->add_option("SCENARIO", compare->file, "Scenario YAML file")->required();
  cmp->add_option("--runs", compare->runs, "Runs: seeds run.seed, run.seed+1, ...")->check(CLI::Range(1, 100000));
  cmp->add_option("--out", compare->out, "Output folder (default: runs/compare-<scenario name>/)");
  cmp->add_option("--seed", compare->seed, "First seed (same as --set run.seed=S)");
  cmp->add_option("--set", compare->sets, "Override a key: --set sheep.count=200 (repeatable)")->allow_extra_args(false);
  cmp->add_flag("--quiet,-q", compare->quiet, "No progress lines");
  cmp->callback([compare, &exit_code] {
    std::vector<std::string> sets = compare->sets;
    if (!compare->seed.empty()) sets.push_back("run.seed=" + compare->seed);
    const auto loaded = loadScenarioOrReport(compare->file, sets);
    if (!loaded) {
      exit_code = 1;
      return;
    }
    const sim::Scenario& scenario = loaded->scenario;
    sim::StopSignals signals;
    CompareOptions c;
    c.runs = compare->runs;
    c.out_dir = compare->out.empty() ? std::filesystem::path("runs") / ("compare-" + scenario.name)
                                     : std::filesystem::path(compare->out);
    c.version = HERDSIM_VERSION;
    c.quiet = compare->quiet;
    c.stop = &signals.flag();
    const std::vector<RunComparison> runs = compareRuns(scenario, c);
    std::printf("%s", compareTable(runs, false).c_str());
    std::printf("compare.csv: %s\n", (c.out_dir / "compare.csv").string().c_str());
    std::int64_t mismatches = 0;
    for (const RunComparison& r : runs) mismatches += r.mismatches;
    if (mismatches != 0) {
      std::fprintf(stderr, "herdsim compare: replayed labels differ from the integrated run in %lld calls\n",
                   static_cast<long long>(mismatches));
    }
    exit_code = signals.flag().load() != 0 ? 128 + signals.flag().load() : (mismatches != 0 ? 3 : 0);
  });
}

}  // namespace herdsim::app
