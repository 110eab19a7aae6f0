// The behaviours phase: one dispatch point per robot kind, from the scenario's behaviour
// choice to the behaviors library's controllers, which see only plain observations.

#include "behaviors/go_to.hpp"
#include "behaviors/shepherd_team.hpp"
#include "behaviors/strombom_sheep.hpp"
#include "behaviors/strombom_shepherd.hpp"
#include "behaviors/wander.hpp"
#include "world_impl.hpp"

namespace sim {

void World::Impl::behave() {
  const std::size_t S = static_cast<std::size_t>(sheep_count), H = static_cast<std::size_t>(shepherd_count);
  const double now = static_cast<double>(tick) / scenario.world.control_hz;
  auto scanOf = [&](std::size_t r) {
    const RangerConfig& rc = *robots[r].ranger;
    behaviors::RangerScan scan;
    scan.ranges = {ranges.data() + range_offsets[r], range_offsets[r + 1] - range_offsets[r]};
    scan.fov = rc.fov;
    scan.max_range = rc.max_range;
    scan.origin_radius = 0.0;  // rays start at the robot's centre
    return scan;
  };
  for (std::size_t i = 0; i < S; ++i) {
    Robot& robot = robots[i];
    behaviors::SheepObservation obs;
    obs.id = static_cast<std::int32_t>(i);
    obs.pose = poses[i];
    obs.velocity = velocities[i];
    obs.sheep = sheep_neighbours.of(i);
    obs.shepherds = sheep_shepherds.of(i);
    obs.ranger = scanOf(i);
    obs.time = now;
    obs.control_period = control_dt;
    obs.drive = robot.limits;
    obs.wheels = robot.wheels;
    obs.body_radius = robot.radius;
    switch (scenario.sheep.behavior) {
      case behaviors::SheepBehavior::Wander:
        commands[i] = behaviors::wanderStep(obs, scenario.sheep.model, robot.behavior_rng);
        break;
      case behaviors::SheepBehavior::Strombom:
        commands[i] = behaviors::strombomSheepStep(obs, scenario.sheep.model, sheep_states[i], robot.behavior_rng);
        break;
    }
  }
  shepherd_observations.resize(H);
  for (std::size_t h = 0; h < H; ++h) {
    Robot& robot = robots[S + h];
    behaviors::ShepherdObservation& obs = shepherd_observations[h];
    obs.id = static_cast<std::int32_t>(h);
    obs.pose = poses[S + h];
    obs.sheep = shepherd_sheep.of(h);
    obs.shepherds = shepherd_shepherds.of(h);
    obs.ranger = scanOf(S + h);
    obs.goal = goal;
    obs.time = now;
    obs.control_period = control_dt;
    obs.drive = robot.limits;
    obs.wheels = robot.wheels;
    obs.body_radius = robot.radius;
    obs.vision_radius = scenario.shepherds.vision_radius;
    obs.arena = scenario.world.size;
    obs.obstacles = &planner_grid;
  }
  const behaviors::ShepherdParams& params = scenario.shepherds.params;
  switch (scenario.shepherds.behavior) {
    case behaviors::ShepherdBehavior::Goto:
      for (std::size_t h = 0; h < H; ++h) {
        behaviors::DriveCommand& c = commands[S + h];
        c = behaviors::gotoStep(shepherd_observations[h], params);
        modes[h] = c.stopped() ? behaviors::ShepherdMode::Idle : behaviors::ShepherdMode::Travelling;
      }
      break;
    case behaviors::ShepherdBehavior::Strombom:
      for (std::size_t h = 0; h < H; ++h)
        commands[S + h] = behaviors::strombomShepherdStep(shepherd_observations[h], params, scenario.sheep.model,
                                                          robots[S + h].behavior_rng, &modes[h]);
      break;
    case behaviors::ShepherdBehavior::Herd: {
      // Each shepherd works from its own view's tracked flocks (the one shared view's when
      // shared); the team coordinates all shepherds within the tick.
      shepherd_flocks.resize(H);
      const auto& views = identification.views;
      for (std::size_t h = 0; h < H; ++h) {
        shepherd_flocks[h] = views.empty() ? std::span<const behaviors::TrackedFlock>{}
                                           : std::span<const behaviors::TrackedFlock>(views[views.size() == 1 ? 0 : h].flocks);
      }
      team.step(shepherd_observations, shepherd_flocks, params, std::span(commands).subspan(S, H));
      for (std::size_t h = 0; h < H; ++h) modes[h] = team.report(static_cast<int>(h)).mode;
      break;
    }
  }
}

}  // namespace sim
