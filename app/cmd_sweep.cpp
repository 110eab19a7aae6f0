// `herdsim sweep`: many seeds and parameter grids, on all cores, as Slurm array shards, or
// over MPI ranks. The work is in sim/sweep.hpp; this file only maps the command line.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "sim/sweep.hpp"
#include "sim/sweep_mpi.hpp"

namespace herdsim::app {

void registerSweep(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<sim::SweepOptions>();
  auto out_dir = std::make_shared<std::string>();
  auto shard = std::make_shared<std::string>();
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
      ->type_name("N");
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
                    (sim::SweepMpi::available() ? "" : " [not available: built without MPI]"));
  cmd->add_flag("--frames", options->frames, "Let the runs render frames (default: output.frames=false)");
  cmd->add_option("--set", options->overrides, "Override a scenario key in every run (repeatable)")
      ->type_name("key.path=value");
  cmd->add_flag("--quiet", options->quiet, "No progress output");
  cmd->add_flag("--dry-run", options->dry_run, "Check the sweep file and every point, print the plan, run nothing");
  cmd->callback([options, out_dir, shard, &exit_code] {
    options->out_dir = *out_dir;
    if (!shard->empty()) {
      try {
        sim::parseShard(*shard, *options);
      } catch (const std::exception& e) {
        std::cerr << "sweep: " << e.what() << "\n";
        exit_code = 1;
        return;
      }
    }
    exit_code = sim::runSweep(*options, std::cout, std::cerr);
  });
}

}  // namespace herdsim::app
