#pragma once
// The one mapping from a motion intent to a differential-drive command, shared by every
// behaviour.
//
// Choice: turn-then-go. The robot turns toward the desired direction at
//   omega = clamp(turn_gain * e, +-max_turn_rate)      (e = heading error, wrapped to [-pi, pi))
// and drives forward at
//   v = |u| * max(0, cos e), then at most max_wheel_speed - |omega| * wheel_base / 2,
// where u is the desired velocity (world frame, m/s).
// Why this one rather than driving a point ahead of the axle (feedback linearisation):
// the sheep model and the shepherd heuristics prescribe a heading and a step length, and
// turn-then-go follows the heading exactly once aligned; cos e means the robot never moves
// away from the desired direction (a target behind it makes it turn on the spot instead of
// reversing or swinging wide), and the wheel-limit rule gives turning priority so the
// command is always feasible. Feedback linearisation drives backwards toward targets
// behind, which real sheep and shepherds do not do.

#include "behaviors/observation.hpp"
#include "behaviors/params.hpp"

namespace behaviors {

/// Command that moves the robot at `pose` along the desired world-frame velocity
/// `velocity` (m/s), within `limits`. A zero velocity gives a zero command.
DriveCommand driveToward(const Pose& pose, Vec2 velocity, const DriveLimits& limits,
                         const DriveParams& params);

/// Desired velocity (m/s) toward `target`: speed min(speed, arrive_gain * distance), so the
/// robot slows down as it arrives instead of overshooting. Zero at the target.
Vec2 velocityToPoint(Vec2 from, Vec2 target, double speed, const DriveParams& params);

/// Command that drives the robot at `pose` to `target` at up to `speed` (m/s).
DriveCommand driveToPoint(const Pose& pose, Vec2 target, double speed, const DriveLimits& limits,
                          const DriveParams& params);

}  // namespace behaviors
