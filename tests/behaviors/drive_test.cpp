#include "behaviors/drive.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "behaviors/vec_math.hpp"

namespace behaviors {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Drive, StraightAheadDrivesWithoutTurning) {
  const Pose pose{1.0, 2.0, 0.3};
  const DriveLimits limits{1.0, 0.3};
  const DriveCommand cmd = driveToward(pose, 0.5 * fromAngle(0.3), limits, DriveParams{});
  EXPECT_NEAR(cmd.v, 0.5, 1e-12);
  EXPECT_NEAR(cmd.omega, 0.0, 1e-12);
}

TEST(Drive, TargetBehindTurnsOnTheSpotAtFullRate) {
  const Pose pose{0.0, 0.0, 0.0};
  const DriveLimits limits{1.0, 0.4};
  const DriveCommand cmd = driveToPoint(pose, {-3.0, 0.1}, 1.0, limits, DriveParams{});
  EXPECT_EQ(cmd.v, 0.0);
  // Target slightly left of straight behind: turn left (counter-clockwise) at the limit.
  EXPECT_NEAR(cmd.omega, limits.maxTurnRate(), 1e-12);
  const DriveCommand right = driveToPoint(pose, {-3.0, -0.1}, 1.0, limits, DriveParams{});
  EXPECT_NEAR(right.omega, -limits.maxTurnRate(), 1e-12);
}

TEST(Drive, LeftAndRightSigns) {
  const Pose pose{0.0, 0.0, kPi / 2};  // facing +y
  const DriveLimits limits{1.0, 0.3};
  const DriveParams params;
  // Facing +y, a target at -x is to the left: positive omega.
  const DriveCommand left = driveToPoint(pose, {-1.0, 3.0}, 1.0, limits, params);
  const DriveCommand right = driveToPoint(pose, {1.0, 3.0}, 1.0, limits, params);
  EXPECT_GT(left.omega, 0.0);
  EXPECT_LT(right.omega, 0.0);
  EXPECT_NEAR(left.omega, -right.omega, 1e-12);
  EXPECT_GT(left.v, 0.0);
  EXPECT_NEAR(left.v, right.v, 1e-12);
}

TEST(Drive, SpeedFallsWithCosineOfHeadingError) {
  const DriveLimits limits{10.0, 0.1};  // wide limits: no saturation
  DriveParams params;
  params.turn_gain = 1.0;
  for (double err : {-1.4, -0.7, -0.2, 0.0, 0.2, 0.7, 1.4}) {
    const DriveCommand cmd = driveToward(Pose{0, 0, 0.5}, 2.0 * fromAngle(0.5 + err), limits, params);
    EXPECT_NEAR(cmd.v, 2.0 * std::cos(err), 1e-9) << err;
    EXPECT_NEAR(cmd.omega, err, 1e-9) << err;
  }
}

TEST(Drive, CommandsStayWithinWheelLimits) {
  const DriveLimits limits{0.8, 0.3};
  DriveParams params;
  params.turn_gain = 5.0;
  for (int i = 0; i < 64; ++i) {
    const double angle = -kPi + 2 * kPi * i / 64.0;
    const DriveCommand cmd = driveToward(Pose{0, 0, 0}, 3.0 * fromAngle(angle), limits, params);
    const double left = cmd.v - cmd.omega * limits.wheel_base / 2;
    const double right = cmd.v + cmd.omega * limits.wheel_base / 2;
    EXPECT_LE(std::abs(left), limits.max_wheel_speed + 1e-12) << angle;
    EXPECT_LE(std::abs(right), limits.max_wheel_speed + 1e-12) << angle;
    EXPECT_GE(cmd.v, 0.0);
  }
}

TEST(Drive, ArrivalSlowsDownAndStopsAtTheTarget) {
  DriveParams params;
  params.arrive_gain = 2.0;
  EXPECT_NEAR(norm(velocityToPoint({0, 0}, {10, 0}, 1.0, params)), 1.0, 1e-12);
  EXPECT_NEAR(norm(velocityToPoint({0, 0}, {0.1, 0}, 1.0, params)), 0.2, 1e-12);
  EXPECT_EQ(norm(velocityToPoint({1, 1}, {1, 1}, 1.0, params)), 0.0);
  const DriveCommand stop = driveToward(Pose{}, {}, DriveLimits{}, params);
  EXPECT_EQ(stop.v, 0.0);
  EXPECT_EQ(stop.omega, 0.0);
}

TEST(Drive, WrapAngle) {
  EXPECT_NEAR(wrapAngle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(-3 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(0.25), 0.25, 1e-12);
}

}  // namespace
}  // namespace behaviors
