// `herdsim run SCENARIO.yaml [--out DIR] [--seed S] [--set k=v]... [--quiet]`: a headless run.
//
// SIGINT/SIGTERM stop the run at the end of the current tick; every output is left valid and
// summary.json says "interrupted" (exit status 128 + signal). A second signal while the
// outputs are being finished is acknowledged and otherwise ignored; a third exits at once
// (the outputs still hold only whole rows and records, and summary.json is never truncated).
#include <algorithm>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "base/signals.hpp"
#include "commands.hpp"
#include "frame_output.hpp"
#include "scenario_input.hpp"
#include "sim/runner.hpp"
#include "scenario/loader.hpp"
#include "sim/world.hpp"

namespace herdsim::app {

void registerRun(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("run", "Run a scenario headless and write metrics, summary and trajectory");
  struct Args {
    std::string file;
    std::string out;
    std::string seed;
    std::vector<std::string> sets;
    bool quiet = false;
    int threads = 0;
    FrameArgs frames;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("SCENARIO", args->file, "Scenario YAML file")->required();
  cmd->add_option("--out", args->out, "Output folder (default: runs/<scenario name>-<seed>/)");
  cmd->add_option("--seed", args->seed, "Seed of every random draw (same as --set run.seed=S)");
  cmd->add_option("--set", args->sets, "Override a key: --set sheep.count=200 (repeatable)")->allow_extra_args(false);
  cmd->add_flag("--quiet,-q", args->quiet, "No progress output");
  cmd->add_option("--threads", args->threads,
                  "Threads that share the sense phase (default: one per core, less one with frames); results do not depend on it")
      ->check(CLI::Range(1, 256));
  addFrameOptions(*cmd, args->frames, true);
  cmd->callback([args, &exit_code] {
    std::vector<std::string> overrides = args->sets;
    if (!args->seed.empty()) overrides.push_back("run.seed=" + args->seed);

    auto loaded = loadScenarioOrReport(args->file, overrides);
    if (!loaded) {
      exit_code = 1;
      return;
    }
    const sim::Scenario& scenario = loaded->scenario;
    sim::World& world = *loaded->world;

    sim::RunOptions options;
    options.out_dir = !args->out.empty()
                          ? std::filesystem::path(args->out)
                          : std::filesystem::path("runs") / (scenario.name + "-" + std::to_string(scenario.run.seed));
    options.version = HERDSIM_VERSION;
    options.progress = sim::progressModeFor(args->quiet, stderr);

    base::StopSignals signals(kStopRepeatMessage);
    options.stop = &signals.flag();
    sim::Runner runner(world, options);
    auto frames = makeFrameObserver(scenario, args->frames, args->quiet);
    // By default the sense phase takes every core, less the one the frame renderer and
    // encoder keep busy (measured on swarm-1000 at 2 cores: sharing it made runs slower).
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    world.setSenseThreads(args->threads > 0 ? args->threads : std::max(1, frames ? cores - 1 : cores));
    if (frames) runner.addObserver(std::move(frames));
    const sim::RunResult result = runner.run();
    if (!args->quiet) {
      std::fprintf(stderr, "herdsim: %s after %.2f s simulated (%lld ticks, %.2f s wall); outputs in %s\n",
                   std::string(sim::outcomeName(result.outcome)).c_str(), result.sim_time,
                   static_cast<long long>(result.ticks), result.wall_seconds, options.out_dir.string().c_str());
    }
    exit_code = result.outcome == sim::RunOutcome::Interrupted ? 128 + result.signal : 0;
  });
}

}  // namespace herdsim::app
