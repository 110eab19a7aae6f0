#include "compare_runs.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "behaviors/flock_identifier.hpp"
#include "flockid/metrics.hpp"
#include "sim/atomic_file.hpp"
#include "sim/runner.hpp"
#include "sim/world.hpp"

namespace herdsim::app {
namespace {

// One view of one labelling tick, as the integrated run handed it to flockid.
struct RecordedView {
  std::vector<std::int32_t> sheep_ids;
  std::vector<flockid::Vec2> positions;
  std::vector<flockid::Observer> observers;
  std::vector<std::int32_t> flock_of;      // flockid's labels, parallel to positions
  std::vector<std::int32_t> tracked_ids;   // stable id of each canonical flock
};

struct RecordedTick {
  std::int64_t tick = 0;
  double identify_us = 0.0;               // whole identify phase, all views
  std::vector<std::int32_t> truth;        // ground truth at sense time, per sheep
  std::vector<RecordedView> views;
};

// Records every labelling tick. The sense phase of tick t sees the poses left by tick t-1,
// so the ground truth of tick t is the one computed after the previous tick (or at begin()).
class Recorder : public sim::TickObserver {
 public:
  explicit Recorder(std::vector<RecordedTick>& ticks) : ticks_(ticks) {}

  void begin(const sim::World& world, const std::filesystem::path&) override {
    truth_ = world.actualFlocks().flock_of;
  }

  void tick(const sim::World& world, const sim::TickReport& report) override {
    if (report.identified && report.identification != nullptr) {
      RecordedTick rec;
      rec.tick = report.tick;
      rec.identify_us = report.phases.identify_us;
      rec.truth = truth_;
      for (const sim::IdentifyView& view : report.identification->views) {
        RecordedView v;
        v.sheep_ids = view.sheep_ids;
        v.positions = view.positions;
        v.observers = view.observers;
        v.flock_of = view.labels.flock_of;
        for (const behaviors::TrackedFlock& f : view.flocks) v.tracked_ids.push_back(f.id);
        rec.views.push_back(std::move(v));
      }
      ticks_.push_back(std::move(rec));
    }
    truth_ = world.actualFlocks().flock_of;
  }

 private:
  std::vector<RecordedTick>& ticks_;
  std::vector<std::int32_t> truth_;
};

// Per sheep, the flock of the first view that saw it (views' flocks kept apart), as the run's
// metrics merge them (sim::identifiedFlocks).
std::vector<std::int32_t> mergeViews(const std::vector<std::vector<std::int32_t>>& flock_of,
                                     const std::vector<RecordedView>& views, std::size_t sheep) {
  std::vector<std::int32_t> out(sheep, flockid::kUnseen);
  std::int32_t offset = 0;
  for (std::size_t v = 0; v < views.size(); ++v) {
    std::int32_t flocks = 0;
    for (std::size_t i = 0; i < views[v].sheep_ids.size(); ++i) {
      const std::int32_t f = flock_of[v][i];
      if (f == flockid::kUnseen) continue;
      flocks = std::max(flocks, f + 1);
      auto& slot = out[static_cast<std::size_t>(views[v].sheep_ids[i])];
      if (slot == flockid::kUnseen) slot = offset + f;
    }
    offset += flocks;
  }
  return out;
}

void add(SideAccuracy& to, const SideAccuracy& a) {
  to.flock_identification += a.flock_identification;
  to.strict_flock_identification += a.strict_flock_identification;
  to.member_accuracy += a.member_accuracy;
  to.correct_flocks += a.correct_flocks;
  to.actual_flocks += a.actual_flocks;
  to.adjusted_rand += a.adjusted_rand;
}

// One labelling tick's scores, in the units SideAccuracy averages.
SideAccuracy sideOf(const flockid::PartitionMetrics& m) {
  return {m.flock_accuracy, m.strict_flock_accuracy, m.member_accuracy,
          static_cast<double>(m.correct_flocks), static_cast<double>(m.actual_flocks), m.adjusted_rand};
}

void divide(SideAccuracy& acc, double n) {
  if (n <= 0) return;
  acc.flock_identification /= n;
  acc.strict_flock_identification /= n;
  acc.member_accuracy /= n;
  acc.correct_flocks /= n;
  acc.actual_flocks /= n;
  acc.adjusted_rand /= n;
}

}  // namespace

TimingStats timingOf(std::vector<double> call_us) {
  TimingStats t;
  t.calls = static_cast<std::int64_t>(call_us.size());
  if (call_us.empty()) return t;
  std::sort(call_us.begin(), call_us.end());
  for (const double us : call_us) t.total_us += us;
  t.mean_us = t.total_us / static_cast<double>(call_us.size());
  auto rank = [&](double q) {
    const std::size_t k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(call_us.size())));
    return call_us[std::min(call_us.size() - 1, k == 0 ? 0 : k - 1)];
  };
  t.p50_us = rank(0.50);
  t.p90_us = rank(0.90);
  t.p99_us = rank(0.99);
  t.max_us = call_us.back();
  return t;
}

std::vector<RunComparison> compareRuns(const sim::Scenario& base, const CompareOptions& options) {
  std::vector<RunComparison> results;
  std::filesystem::create_directories(options.out_dir);
  for (int r = 0; r < options.runs; ++r) {
    if (options.stop != nullptr && options.stop->load() != 0) break;
    sim::Scenario scenario = base;
    scenario.run.seed = base.run.seed + static_cast<std::uint64_t>(r);

    // Integrated: the real run loop, with the recorder as one more observer.
    std::vector<RecordedTick> ticks;
    sim::World world(scenario);
    sim::RunOptions run_options;
    run_options.out_dir = options.out_dir / "runs" / ("seed-" + std::to_string(scenario.run.seed));
    run_options.version = options.version;
    run_options.stop = options.stop;
    sim::Runner runner(world, run_options);
    runner.addObserver(std::make_unique<Recorder>(ticks));
    const sim::RunResult run = runner.run();

    RunComparison cmp;
    cmp.seed = scenario.run.seed;
    cmp.outcome = std::string(sim::outcomeName(run.outcome));
    cmp.ticks = run.ticks;
    cmp.sim_time = run.sim_time;
    cmp.time_to_goal = run.time_to_goal;
    cmp.wall_seconds = run.wall_seconds;
    cmp.labelling_ticks = static_cast<std::int64_t>(ticks.size());

    // Standalone: the same observations through flockid alone, one identifier per view as
    // in the loop (so stable ids can be checked too), timed per call.
    const flockid::PointLabelConfig config = sim::labelConfig(scenario);
    std::vector<behaviors::FlockIdentifier> identifiers;
    std::vector<double> integrated_us, standalone_us;
    const std::size_t sheep = static_cast<std::size_t>(world.sheepCount());
    for (const RecordedTick& rec : ticks) {
      if (identifiers.size() < rec.views.size()) identifiers.resize(rec.views.size());
      std::vector<std::vector<std::int32_t>> recorded(rec.views.size()), replayed(rec.views.size());
      for (std::size_t v = 0; v < rec.views.size(); ++v) {
        const RecordedView& view = rec.views[v];
        const auto start = std::chrono::steady_clock::now();
        const auto& flocks = identifiers[v].identify(view.sheep_ids, view.positions, view.observers, config);
        standalone_us.push_back(
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
        integrated_us.push_back(rec.identify_us / static_cast<double>(rec.views.size()));
        bool same = identifiers[v].labels().flock_of == view.flock_of && flocks.size() == view.tracked_ids.size();
        for (std::size_t k = 0; same && k < flocks.size(); ++k) same = flocks[k].id == view.tracked_ids[k];
        if (!same) ++cmp.mismatches;
        recorded[v] = view.flock_of;
        replayed[v] = identifiers[v].labels().flock_of;
      }
      add(cmp.integrated, sideOf(flockid::comparePartitions(rec.truth, mergeViews(recorded, rec.views, sheep))));
      add(cmp.standalone, sideOf(flockid::comparePartitions(rec.truth, mergeViews(replayed, rec.views, sheep))));
    }
    divide(cmp.integrated, static_cast<double>(ticks.size()));
    divide(cmp.standalone, static_cast<double>(ticks.size()));
    cmp.integrated_time = timingOf(std::move(integrated_us));
    cmp.standalone_time = timingOf(std::move(standalone_us));
    if (!options.quiet) {
      std::fprintf(stderr, "compare: seed %llu: %s, %lld labelling ticks, %lld mismatches\n",
                   static_cast<unsigned long long>(cmp.seed), cmp.outcome.c_str(),
                   static_cast<long long>(cmp.labelling_ticks), static_cast<long long>(cmp.mismatches));
    }
    results.push_back(std::move(cmp));
    if (run.outcome == sim::RunOutcome::Interrupted) break;
  }
  sim::writeFileAtomic(options.out_dir / "compare.csv", compareCsv(results));
  return results;
}

namespace {

void writeSide(std::ostringstream& out, const SideAccuracy& a, const TimingStats& t) {
  out << ',' << a.flock_identification << ',' << a.strict_flock_identification << ','
      << a.member_accuracy << ',' << a.correct_flocks << ',' << a.actual_flocks << ','
      << a.adjusted_rand << ',' << t.calls << ',' << t.total_us << ',' << t.mean_us << ','
      << t.p50_us << ',' << t.p90_us << ',' << t.p99_us << ',' << t.max_us;
}

// Means over runs of every number of the comparison (what the table and the mean row show).
RunComparison meanOf(const std::vector<RunComparison>& runs) {
  RunComparison m;
  const double n = static_cast<double>(runs.size());
  if (runs.empty()) return m;
  auto addTime = [](TimingStats& to, const TimingStats& t) {
    to.calls += t.calls;
    to.total_us += t.total_us;
    to.mean_us += t.mean_us;
    to.p50_us += t.p50_us;
    to.p90_us += t.p90_us;
    to.p99_us += t.p99_us;
    to.max_us = std::max(to.max_us, t.max_us);
  };
  for (const RunComparison& r : runs) {
    m.ticks += r.ticks;
    m.sim_time += r.sim_time;
    m.wall_seconds += r.wall_seconds;
    m.labelling_ticks += r.labelling_ticks;
    m.mismatches += r.mismatches;
    add(m.integrated, r.integrated);
    add(m.standalone, r.standalone);
    addTime(m.integrated_time, r.integrated_time);
    addTime(m.standalone_time, r.standalone_time);
  }
  divide(m.integrated, n);
  divide(m.standalone, n);
  for (TimingStats* t : {&m.integrated_time, &m.standalone_time}) {
    t->mean_us /= n;
    t->p50_us /= n;
    t->p90_us /= n;
    t->p99_us /= n;
  }
  m.sim_time /= n;
  m.wall_seconds /= n;
  return m;
}

}  // namespace

std::string compareCsv(const std::vector<RunComparison>& runs) {
  std::ostringstream out;
  out.precision(10);
  out << "seed,outcome,ticks,sim_time_s,time_to_goal_s,wall_s,labelling_ticks,mismatches";
  for (const char* side : {"integrated", "standalone"}) {
    for (const char* col : {"flock_identification", "strict_flock_identification", "member_accuracy",
                            "correct_flocks", "actual_flocks", "adjusted_rand", "calls", "label_total_us",
                            "label_mean_us", "label_p50_us", "label_p90_us", "label_p99_us", "label_max_us"})
      out << ',' << side << '_' << col;
  }
  out << ",integrated_label_share\n";
  auto row = [&](const RunComparison& r, const std::string& seed) {
    out << seed << ',' << r.outcome << ',' << r.ticks << ',' << r.sim_time << ',';
    if (r.time_to_goal) out << *r.time_to_goal;
    out << ',' << r.wall_seconds << ',' << r.labelling_ticks << ',' << r.mismatches;
    writeSide(out, r.integrated, r.integrated_time);
    writeSide(out, r.standalone, r.standalone_time);
    out << ',' << (r.wall_seconds > 0 ? r.integrated_time.total_us / (r.wall_seconds * 1e6) : 0.0) << '\n';
  };
  for (const RunComparison& r : runs) row(r, std::to_string(r.seed));
  if (!runs.empty()) {
    RunComparison m = meanOf(runs);
    m.outcome = "";
    row(m, "mean");
  }
  return out.str();
}

std::string compareTable(const std::vector<RunComparison>& runs, bool markdown) {
  const RunComparison m = meanOf(runs);
  char buf[512];
  std::ostringstream out;
  auto line = [&](const char* name, const std::string& a, const std::string& b) {
    if (markdown) {
      std::snprintf(buf, sizeof buf, "| %s | %s | %s |\n", name, a.c_str(), b.c_str());
    } else {
      std::snprintf(buf, sizeof buf, "%-40s %18s %18s\n", name, a.c_str(), b.c_str());
    }
    out << buf;
  };
  auto num = [](double v, int digits) {
    char s[64];
    std::snprintf(s, sizeof s, "%.*f", digits, v);
    return std::string(s);
  };
  if (markdown) {
    out << "| | standalone (replay) | integrated (in the loop) |\n|---|---|---|\n";
  } else {
    line("", "standalone", "integrated");
  }
  line("Flock identification (%, Eq. 1)", num(m.standalone.flock_identification, 2),
       num(m.integrated.flock_identification, 2));
  line("Flock identification (%, strict)", num(m.standalone.strict_flock_identification, 2),
       num(m.integrated.strict_flock_identification, 2));
  line("Average correct flocks detected", num(m.standalone.correct_flocks, 2), num(m.integrated.correct_flocks, 2));
  line("Average actual flocks", num(m.standalone.actual_flocks, 2), num(m.integrated.actual_flocks, 2));
  line("Labelling time per call (us, mean)", num(m.standalone_time.mean_us, 2), num(m.integrated_time.mean_us, 2));
  line("Labelling time per call (us, p50)", num(m.standalone_time.p50_us, 2), num(m.integrated_time.p50_us, 2));
  line("Labelling time per call (us, p99)", num(m.standalone_time.p99_us, 2), num(m.integrated_time.p99_us, 2));
  line("Labelling time per run (s)", num(m.standalone_time.total_us / 1e6 / std::max<double>(1, double(runs.size())), 4),
       num(m.integrated_time.total_us / 1e6 / std::max<double>(1, double(runs.size())), 4));
  line("Whole run wall time (s)", "-", num(m.wall_seconds, 3));
  line("Share of the run spent labelling (%)", "-",
       num(m.wall_seconds > 0 ? 100.0 * m.integrated_time.total_us / std::max<double>(1, double(runs.size())) /
                                    (m.wall_seconds * 1e6)
                              : 0.0,
           2));
  line("Replayed calls whose labels differ", std::to_string(m.mismatches), "-");
  return out.str();
}

}  // namespace herdsim::app
