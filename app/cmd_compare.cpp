// `herdsim compare`: integrated vs standalone labelling on a scenario (the study's Table II;
// study/compare_runs does the work).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "base/signals.hpp"
#include "commands.hpp"
#include "experiment_args.hpp"
#include "scenario_input.hpp"
#include "study/compare_runs.hpp"

namespace herdsim::app {

void registerCompare(CLI::App& app, int& exit_code) {
  struct CompareArgs {
    std::string file;
    int runs = 10;
    int snapshots = 0;
    int repeats = 25;
    std::string methods;
    std::string algorithms = "run-scan";
    std::string out;
    std::string seed;
    std::vector<std::string> sets;
    bool quiet = false;
  };
  auto args = std::make_shared<CompareArgs>();
  auto* cmd = app.add_subcommand("compare", "Integrated vs standalone labelling on a scenario (Table II)");
  cmd->add_option("SCENARIO", args->file, "Scenario YAML file")->required();
  cmd->add_option("--runs", args->runs, "Runs: seeds run.seed, run.seed+1, ...")->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("--snapshots", args->snapshots,
                  "Standalone side: also label every K-th tick's scene of the run (0: the starting scene only)")
      ->check(CLI::Range(0, 1000000000))
      ->capture_default_str();
  cmd->add_option("--repeats", args->repeats, "Timed rounds of the standalone side over the run's scenes")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--methods", args->methods,
                  "Further methods scored on the standalone scenes, comma-separated (default: only the scenario's)");
  cmd->add_option("--algorithms", args->algorithms, "Grid scans for --methods grid: run-scan, two-pass")->capture_default_str();
  cmd->add_option("--out", args->out, "Output folder (default: runs/compare-<scenario name>/)");
  cmd->add_option("--seed", args->seed, "First seed (same as --set run.seed=S)");
  cmd->add_option("--set", args->sets, "Override a key: --set sheep.count=200 (repeatable)")->allow_extra_args(false);
  cmd->add_flag("--quiet,-q", args->quiet, "No progress lines");
  cmd->callback([args, &exit_code] {
    std::vector<std::string> sets = args->sets;
    if (!args->seed.empty()) sets.push_back("run.seed=" + args->seed);
    study::CompareOptions c;
    if (!args->methods.empty()) {
      StandaloneArgs parse;
      parse.methods = args->methods;
      parse.algorithms = args->algorithms;
      const study::StandaloneOptions o = standaloneOptions(parse);
      c.also = study::labellingsOf(o.methods, o.algorithms);
    }
    const auto loaded = loadScenarioOrReport(args->file, sets);
    if (!loaded) {
      exit_code = 1;
      return;
    }
    const sim::Scenario& scenario = loaded->scenario;
    const std::string own = scenarioLabelling(scenario);
    std::erase_if(c.also, [&](const study::Labelling& l) { return l.name() == own; });
    base::StopSignals signals(kStopRepeatMessage);
    c.runs = args->runs;
    c.snapshots = args->snapshots;
    c.repeats = args->repeats;
    c.out_dir = args->out.empty() ? std::filesystem::path("runs") / ("compare-" + scenario.name)
                                  : std::filesystem::path(args->out);
    c.version = HERDSIM_VERSION;
    c.quiet = args->quiet;
    c.stop = &signals.flag();
    const std::vector<study::RunComparison> runs = study::compareRuns(scenario, c);
    std::printf("%s", study::compareTable(runs, false).c_str());
    std::printf("compare.csv: %s\n", (c.out_dir / "compare.csv").string().c_str());
    std::int64_t mismatches = 0;
    for (const study::RunComparison& r : runs) mismatches += r.mismatches;
    if (mismatches != 0) {
      std::fprintf(stderr, "herdsim compare: replayed labels differ from the integrated run in %lld calls\n",
                   static_cast<long long>(mismatches));
    }
    exit_code = signals.flag().load() != 0 ? 128 + signals.flag().load() : (mismatches != 0 ? 3 : 0);
  });
}

}  // namespace herdsim::app
