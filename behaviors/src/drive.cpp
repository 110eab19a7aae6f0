#include "behaviors/drive.hpp"

#include <algorithm>
#include <cmath>

#include "behaviors/vec_math.hpp"

namespace behaviors {

DriveCommand driveToward(const Pose& pose, Vec2 velocity, const DriveLimits& limits,
                         const DriveParams& params) {
  const double speed = norm(velocity);
  if (speed <= 0.0) return {};
  const double error = wrapAngle(angleOf(velocity) - pose.theta);
  const double max_turn = limits.maxTurnRate();
  DriveCommand command;
  command.omega = std::clamp(params.turn_gain * error, -max_turn, max_turn);
  // Turning has priority: the forward speed gets what the wheels have left.
  const double wheel_room = limits.max_wheel_speed - std::abs(command.omega) * limits.wheel_base / 2.0;
  command.v = std::clamp(speed * std::max(0.0, std::cos(error)), 0.0, std::max(0.0, wheel_room));
  return command;
}

Vec2 velocityToPoint(Vec2 from, Vec2 target, double speed, const DriveParams& params) {
  const Vec2 offset = target - from;
  const double dist = norm(offset);
  if (dist <= 0.0) return {};
  return std::min(speed, params.arrive_gain * dist) * unit(offset);
}

DriveCommand driveToPoint(const Pose& pose, Vec2 target, double speed, const DriveLimits& limits,
                          const DriveParams& params) {
  return driveToward(pose, velocityToPoint(pose.position(), target, speed, params), limits, params);
}

}  // namespace behaviors
