// `herdsim render RUN_DIR [--out DIR] [--size WxH] [--every K] [--links] [--trails N]
// [--video FILE] [--png-level L] [--quiet]`: re-renders the frames of a recorded run from its
// trajectory.bin, without simulating it again (other size, other overlays).
//
// The static scene (arena, obstacles, bitmap map, goal) comes from RUN_DIR/scenario.yaml
// (the resolved scenario the run wrote); robots, the goal count and the shepherds'
// labelling from the trajectory records. Flock ids are made stable by running a
// behaviors::FlockTracker over the recorded labellings of the first view, as the run did;
// when the trajectory was thinned (output.trajectory_every > 1) the tracker sees fewer
// labellings than the run did, so ids (colours) can differ from the run's own frames.
// Shepherd modes and steering points are not recorded and are not drawn.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "behaviors/flock_tracker.hpp"
#include "commands.hpp"
#include "flockid/point_labeller.hpp"
#include "flockid/truth.hpp"
#include "frame_output.hpp"
#include "render/links.hpp"
#include "scenario/loader.hpp"
#include "sim/trajectory.hpp"
#include "sim/world.hpp"

namespace herdsim::app {
namespace {

namespace fs = std::filesystem;

// Rebuilds snapshots from trajectory records on top of the run's static scene.
class SnapshotReplay {
 public:
  SnapshotReplay(const sim::Scenario& scenario, const sim::Snapshot& scene)
      : scenario_(scenario), scene_(scene) {}

  // Updates the flocks from `record` (when it labelled) and returns the frame.
  sim::Snapshot next(const sim::TrajectoryRecord& record, const sim::TrajectoryHeader& header) {
    const auto S = static_cast<std::size_t>(header.sheep);
    if (!record.views.empty()) {
      const sim::IdentifyView& view = record.views.front();
      flocks_ = tracker_.update(view.sheep_ids, view.positions, view.labels);
    }
    sim::Snapshot s = scene_;
    s.sheep.resize(S);
    positions_.resize(S);
    for (std::size_t i = 0; i < S; ++i) {
      const behaviors::Pose& p = record.poses[i];
      s.sheep[i].position = positions_[i] = {p.x, p.y};
      s.sheep[i].heading = p.theta;
      s.sheep[i].radius = header.radii[i];
      s.sheep[i].flock = flockid::kUnseen;
      const behaviors::GoalRegion goal{scene_.goal.circle, scene_.goal.centre, scene_.goal.radius, scene_.goal.half_size};
      s.sheep[i].in_goal = goal.contains(s.sheep[i].position);
    }
    s.shepherds.resize(static_cast<std::size_t>(header.shepherds));
    for (std::size_t h = 0; h < s.shepherds.size(); ++h) {
      const behaviors::Pose& p = record.poses[S + h];
      s.shepherds[h].position = {p.x, p.y};
      s.shepherds[h].heading = p.theta;
      s.shepherds[h].radius = header.radii[S + h];
      s.shepherds[h].vision_radius = scenario_.shepherds.vision_radius;
      s.shepherds[h].mode.clear();
      s.shepherds[h].target_flock = flockid::kUnseen;
    }
    s.markers.clear();
    s.flocks.clear();
    for (const behaviors::TrackedFlock& f : flocks_) {
      for (const std::int32_t member : f.members)
        if (member >= 0 && static_cast<std::size_t>(member) < S) s.sheep[static_cast<std::size_t>(member)].flock = f.id;
      s.flocks.push_back({f.id, static_cast<std::int32_t>(f.members.size()), f.centre, f.enclosing.centre,
                          f.enclosing.radius});
    }
    flockid::labelTruth(truth_labeller_, positions_, scenario_.flockid.comm_range, truth_);
    s.time = record.time;
    s.tick = record.tick;
    s.flocks_identified = static_cast<std::int32_t>(s.flocks.size());
    s.flocks_actual = static_cast<std::int32_t>(truth_.flocks.size());
    s.sheep_in_goal = record.sheep_in_goal;
    return s;
  }

 private:
  const sim::Scenario& scenario_;
  const sim::Snapshot& scene_;
  behaviors::FlockTracker tracker_;
  std::vector<behaviors::TrackedFlock> flocks_;
  flockid::PointLabeller truth_labeller_;
  flockid::PointLabels truth_;
  std::vector<flockid::Vec2> positions_;
};

// Renders every `every`-th record of RUN_DIR's trajectory; returns the process exit code.
int renderRun(const fs::path& run_dir, const fs::path& out_dir, const FrameArgs& args, bool quiet) {
  const fs::path scenario_file = run_dir / "scenario.yaml";
  const fs::path trajectory_file = run_dir / "trajectory.bin";
  if (!fs::exists(scenario_file)) {
    std::fprintf(stderr, "herdsim render: %s: no such file (is %s a run folder?)\n", scenario_file.c_str(),
                 run_dir.c_str());
    return 1;
  }
  sim::Scenario scenario;
  try {
    scenario = sim::loadScenario(scenario_file);
  } catch (const sim::ScenarioError& e) {
    for (const sim::ScenarioIssue& issue : e.issues()) std::fprintf(stderr, "%s\n", issue.str().c_str());
    return 1;
  }
  if (!fs::exists(trajectory_file)) {
    std::fprintf(stderr, "herdsim render: %s: no such file (the run had output.trajectory off)\n",
                 trajectory_file.c_str());
    return 1;
  }
  sim::TrajectoryReader reader(trajectory_file);
  const sim::TrajectoryHeader& header = reader.header();
  if (header.sheep != scenario.sheep.count || header.shepherds != scenario.shepherds.count)
    throw std::runtime_error(trajectory_file.string() + ": holds " + std::to_string(header.sheep) + " sheep and " +
                             std::to_string(header.shepherds) + " shepherds but " + scenario_file.string() +
                             " describes " + std::to_string(scenario.sheep.count) + " and " +
                             std::to_string(scenario.shepherds.count));

  // The static scene exactly as the run's World built it.
  const sim::Snapshot scene = sim::World(scenario).snapshot(false);
  const int every = args.every > 0 ? args.every : 1;
  const double fps = header.control_hz / (static_cast<double>(header.record_every) * every);

  // Stale frames of an earlier rendering would mix with these.
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(out_dir / "frames", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("frame_", 0) == 0 && entry.path().extension() == ".png") fs::remove(entry.path());
  }
  FrameArgs frame_args = args;
  frame_args.frames = true;
  render::FrameExporter exporter(frameExportOptions(scenario, frame_args, out_dir, fps));
  if (!quiet) {
    const auto& o = exporter.renderOptions();
    std::fprintf(stderr, "herdsim: rendering %s at %dx%d with %s\n", trajectory_file.c_str(), o.width, o.height,
                 exporter.glInfo().c_str());
  }
  SnapshotReplay replay(scenario, scene);
  sim::TrajectoryRecord record;
  std::int64_t index = 0;
  while (reader.next(record)) {
    // The tracker must see every record's labelling, drawn or not.
    sim::Snapshot snapshot = replay.next(record, header);
    if (index++ % every != 0) continue;
    if (args.links) snapshot.links = render::linksWithin(snapshot, scenario.flockid.comm_range);
    exporter.add(std::move(snapshot));
  }
  exporter.close();
  if (reader.truncated())
    std::fprintf(stderr, "herdsim render: warning: %s: stopped at record %lld: %s\n", trajectory_file.c_str(),
                 static_cast<long long>(reader.records()), reader.problem().c_str());
  if (!quiet)
    std::fprintf(stderr, "herdsim: %lld frames in %s, contact sheet %s\n", static_cast<long long>(exporter.frames()),
                 (out_dir / "frames").c_str(), exporter.overviewPath().c_str());
  return 0;
}

}  // namespace

void registerRender(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("render", "Re-render the frames of a recorded run from its trajectory");
  struct Args {
    std::string run_dir;
    std::string out;
    FrameArgs frames;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("RUN_DIR", args->run_dir, "Folder of a run (scenario.yaml, trajectory.bin)")->required();
  cmd->add_option("--out", args->out, "Where frames/ and overview.png go (default: RUN_DIR)");
  addFrameOptions(*cmd, args->frames, false);
  cmd->add_flag("--quiet,-q", args->quiet, "No progress output");
  cmd->callback([args, &exit_code] {
    try {
      exit_code = renderRun(args->run_dir, args->out.empty() ? fs::path(args->run_dir) : fs::path(args->out),
                            args->frames, args->quiet);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "herdsim render: %s\n", e.what());
      exit_code = 1;
    }
  });
}

}  // namespace herdsim::app
