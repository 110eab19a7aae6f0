// `herdsim experiment standalone|paper`: the study's experiments (study/ does the work).
#include <chrono>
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
#include "study/experiment_report.hpp"
#include "study/standalone_experiment.hpp"

namespace herdsim::app {
namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Draws the figures, writes report.md and says which figures were skipped.
void finishReport(study::ReportInput& report, const std::filesystem::path& out,
                  std::chrono::steady_clock::time_point start) {
  report.wall_seconds = secondsSince(start);
  study::writeExperimentReport(out, report);
  for (const study::Figure& f : report.figures) {
    if (!f.made) std::fprintf(stderr, "herdsim: figure %s skipped: %s\n", f.name.c_str(), f.note.c_str());
  }
  std::printf("report: %s\n", (out / "report.md").string().c_str());
}

}  // namespace

void registerExperiment(CLI::App& app, int& exit_code) {
  auto* experiment = app.add_subcommand("experiment", "Rerun the study's experiments (tables, figures, report)");
  experiment->require_subcommand(1);

  struct StandaloneCommand {
    StandaloneArgs standalone;
    std::string out = "runs/experiment-standalone";
  };
  auto standalone = std::make_shared<StandaloneCommand>();
  auto* sa = experiment->add_subcommand("standalone", "Flock identification on generated scene sets, every labelling");
  addStandaloneOptions(sa, standalone->standalone);
  sa->add_option("--out", standalone->out, "Output folder")->capture_default_str();
  sa->callback([standalone, &exit_code] {
    const auto start = std::chrono::steady_clock::now();
    const study::StandaloneOptions o = standaloneOptions(standalone->standalone);
    const std::filesystem::path out = standalone->out;
    study::ReportInput report;
    report.version = HERDSIM_VERSION;
    report.standalone_options = o;
    report.standalone = study::runStandalone(o);
    study::writeStandaloneCsvs(out, report.standalone);
    report.commands.push_back(standaloneCommand(standalone->standalone, out));
    std::printf("standalone: %zu rows in %s\n", report.standalone.rows.size(), (out / "standalone.csv").string().c_str());
    finishReport(report, out, start);
    exit_code = 0;
  });

  struct PaperCommand {
    StandaloneArgs standalone;
    int runs = 10;
    int snapshots = 40;
    std::string scenario;
    std::string out = "runs/experiment-paper";
    bool quiet = false;
  };
  auto paper = std::make_shared<PaperCommand>();
  auto* pa = experiment->add_subcommand("paper",
                                        "The study's setup: standalone over 6..40 workspaces, compare on paper-40x40");
  addStandaloneOptions(pa, paper->standalone);
  pa->add_option("--runs", paper->runs, "Runs (seeds) of the comparison")->check(CLI::Range(1, 100000))->capture_default_str();
  pa->add_option("--snapshots", paper->snapshots,
                 "Standalone side of the comparison: also every K-th tick's scene (0: tick 0 only; 40 = every 10 s of paper-40x40)")
      ->check(CLI::Range(0, 1000000000))
      ->capture_default_str();
  pa->add_option("--scenario", paper->scenario, "Scenario of the comparison (default: scenarios/paper-40x40.yaml)");
  pa->add_option("--out", paper->out, "Output folder")->capture_default_str();
  pa->add_flag("--quiet,-q", paper->quiet, "No progress lines");
  pa->callback([paper, &exit_code] {
    const auto start = std::chrono::steady_clock::now();
    const study::StandaloneOptions o = standaloneOptions(paper->standalone);
    const std::filesystem::path out = paper->out;
    const std::string scenario_file = paper->scenario.empty() ? bundledScenario("paper-40x40.yaml") : paper->scenario;
    const auto loaded = loadScenarioOrReport(scenario_file, {});
    if (!loaded) {
      exit_code = 1;
      return;
    }
    const sim::Scenario& scenario = loaded->scenario;
    study::ReportInput report;
    report.version = HERDSIM_VERSION;
    report.standalone_options = o;
    report.standalone = study::runStandalone(o);
    study::writeStandaloneCsvs(out, report.standalone);

    base::StopSignals signals(kStopRepeatMessage);
    study::CompareOptions c;
    c.runs = paper->runs;
    c.out_dir = out;
    c.version = HERDSIM_VERSION;
    c.quiet = paper->quiet;
    c.stop = &signals.flag();
    c.snapshots = paper->snapshots;
    c.repeats = o.repeats;
    const std::string own = scenarioLabelling(scenario);
    for (const study::Labelling& l : study::labellingsOf(o.methods, o.algorithms)) {
      if (l.name() != own) c.also.push_back(l);
    }
    report.compare = study::compareRuns(scenario, c);
    report.compare_scenario = scenario_file;
    report.compare_method = own;
    report.compare_options = c;
    report.commands.push_back("herdsim experiment paper --sets " + std::to_string(o.sets) + " --seed " +
                              std::to_string(o.seed) + " --runs " + std::to_string(paper->runs) + " --snapshots " +
                              std::to_string(paper->snapshots) + " --scenario " + scenario_file + " --out " +
                              out.string());
    report.commands.push_back("# which runs: " + standaloneCommand(paper->standalone, out));
    report.commands.push_back("# and: herdsim compare " + scenario_file + " --runs " + std::to_string(paper->runs) +
                              " --snapshots " + std::to_string(paper->snapshots) + " --repeats " +
                              std::to_string(o.repeats) + " --methods " + paper->standalone.methods +
                              " --algorithms " + paper->standalone.algorithms + " --out " + out.string());
    std::printf("%s", study::compareTable(report.compare, false).c_str());
    finishReport(report, out, start);
    std::int64_t mismatches = 0;
    for (const study::RunComparison& r : report.compare) mismatches += r.mismatches;
    exit_code = signals.flag().load() != 0 ? 128 + signals.flag().load() : (mismatches != 0 ? 3 : 0);
  });
}

}  // namespace herdsim::app
