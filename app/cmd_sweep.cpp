// `herdsim sweep`: many seeds and parameter grids, on all cores, as Slurm array shards, or
// over MPI ranks. The work is in the sweep library (sweep/sweep.hpp); this file maps the
// command line, builds each run's `herdsim run` command and maps the outcome to an exit status.
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "sweep/mpi.hpp"
#include "sweep/sweep.hpp"

namespace herdsim::app {
namespace {

// This very program (/proc/self/exe resolved): every run is `herdsim run` of the same build.
std::filesystem::path currentExecutable() {
  std::error_code ec;
  auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot resolve /proc/self/exe: " + ec.message());
  return path;
}

// `exe run SCENARIO --out RUN_DIR --seed S --set k=v... --set output.frames=<frames>
// --threads 1 --quiet`.
sweep::Command runCommand(std::filesystem::path exe, bool frames) {
  return [exe = std::move(exe), frames](const sweep::Plan& plan, const sweep::Run& run,
                                        const std::filesystem::path& dir) {
    std::vector<std::string> argv{exe.string(), "run", plan.spec.scenario.string(), "--out", dir.string(),
                                  "--seed", std::to_string(run.seed)};
    for (const std::string& o : plan.overrides(run)) {
      argv.push_back("--set");
      argv.push_back(o);
    }
    argv.push_back("--set");
    argv.push_back(frames ? "output.frames=true" : "output.frames=false");
    // The sweep already fills the cores with runs.
    argv.push_back("--threads");
    argv.push_back("1");
    argv.push_back("--quiet");
    return argv;
  };
}

// 0 done (failed runs are recorded, not fatal); 1 a user error; 3 --collect found unfinished
// runs; 128 + signal when stopped by SIGINT/SIGTERM.
int exitStatus(const sweep::Result& result) {
  switch (result.status) {
    case sweep::Result::Status::Done: return 0;
    case sweep::Result::Status::Invalid: return 1;
    case sweep::Result::Status::Incomplete: return 3;
    case sweep::Result::Status::Stopped: return 128 + result.signal;
  }
  return 1;
}

}  // namespace

void registerSweep(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<sweep::Options>();
  auto out_dir = std::make_shared<std::string>();
  auto shard = std::make_shared<std::string>();
  auto frames = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("sweep", "Run a parameter grid x seeds, locally, in Slurm shards or over MPI");
  cmd->description(
      "Run every point of a parameter grid with every seed, each run a `herdsim run` child process.\n"
      "  herdsim sweep SWEEP.yaml [--out DIR] [-j N] [--resume] [--set key=value]...\n"
      "  herdsim sweep SWEEP.yaml --shard I/N     (one Slurm array task; then --collect)\n"
      "  mpirun -n K herdsim sweep SWEEP.yaml --mpi\n"
      "Writes DIR/runs/<point>/<seed>/ (the run's outputs), DIR/sweep.csv (one row per run),\n"
      "DIR/points.csv (success rate with a Wilson 95% interval, times) and, for two parameters,\n"
      "DIR/heatmap.png (gnuplot). See docs/sweeps.md and docs/cluster.md.");
  cmd->add_option("sweep", options->sweep_file, "Sweep file (YAML)")->required()->type_name("SWEEP.yaml");
  cmd->add_option("--out", *out_dir, "Sweep directory (default: runs/sweep-<sweep file stem>)")->type_name("DIR");
  cmd->add_option("-j,--jobs", options->jobs,
                  "Runs at a time, each a child process (default: every core; with --mpi: 1 per rank)")
      ->type_name("N")
      ->check(CLI::Range(std::size_t{1}, std::size_t{4096}));
  cmd->add_option("--run-timeout", options->run_timeout_s,
                  "Seconds of wall-clock time one run may take before it is stopped (SIGTERM, then SIGKILL "
                  "after 10 s) and recorded failed; 0: no limit (default: 600 + 20 x the point's "
                  "run.time_limit, at most a week)")
      ->type_name("S")
      ->check(CLI::Range(0.0, 1e9));
  cmd->add_flag("--resume", options->resume,
                "Continue the sweep in DIR: skip finished runs, redo unfinished (.partial) ones");
  cmd->add_flag("--retry-failed", options->retry_failed,
                "With --resume or --shard: redo failed and invalid runs as well");
  cmd->add_option("--shard", *shard,
                  "Run only the runs with index % N == I (I defaults to $SLURM_ARRAY_TASK_ID when only N is "
                  "given); finished runs of the shard are skipped, so a requeued task resumes")
      ->type_name("I/N");
  cmd->add_flag("--collect", options->collect,
                "Only rebuild sweep.csv, points.csv and the heat map from DIR/runs (exit 3 while runs are missing)");
  cmd->add_flag("--mpi", options->mpi,
                std::string("Distribute the runs over MPI ranks (rank 0 hands them out)") +
                    (sweep::Mpi::available() ? "" : " [not available: built without MPI]"));
  cmd->add_flag("--frames", *frames, "Let the runs render frames (default: output.frames=false)");
  cmd->add_option("--set", options->overrides, "Override a scenario key in every run (repeatable)")
      ->type_name("key.path=value");
  cmd->add_flag("--quiet", options->quiet, "No progress output");
  cmd->add_flag("--dry-run", options->dry_run, "Check the sweep file and every point, print the plan, run nothing");
  cmd->callback([options, out_dir, shard, frames, &exit_code] {
    options->out_dir = *out_dir;
    if (!shard->empty()) {
      try {
        sweep::parseShard(*shard, *options);
      } catch (const std::exception& e) {
        std::cerr << "sweep: " << e.what() << "\n";
        exit_code = 1;
        return;
      }
    }
    try {
      options->command = runCommand(currentExecutable(), *frames);
    } catch (const std::exception& e) {
      std::cerr << "sweep: " << e.what() << "\n";
      exit_code = 1;
      return;
    }
    exit_code = exitStatus(sweep::runSweep(*options, std::cout, std::cerr));
  });
}

}  // namespace herdsim::app
