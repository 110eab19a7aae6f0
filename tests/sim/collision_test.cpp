// Robots at full speed do not pass through walls, obstacles, map boxes or each other.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "world_test_support.hpp"

namespace sim {
namespace {

constexpr double kSkin = 0.03;  // m, Box2D's contact slop and polygon skin

class Collisions : public ::testing::TestWithParam<double> {};  // max wheel speed, m/s

TEST_P(Collisions, RobotsStopAtTheWalls) {
  const double speed = GetParam();
  Scenario s = testing::smallArena({{10.0, 10.0}, {10.0, 12.0}, {3.0, 3.0}, {17.0, 3.0}});
  s.sheep.robot.max_wheel_speed = speed;
  s.sheep.robot.max_wheel_accel = 100.0;
  World world(s);
  const double headings[] = {0.0, std::numbers::pi / 2, std::numbers::pi, -std::numbers::pi / 2 + 0.3};
  for (int i = 0; i < 4; ++i) world.setPose(i, {world.poses()[i].x, world.poses()[i].y, headings[i]});
  testing::driveAll(world, {speed, 0.0});
  const double r = s.sheep.robot.radius;
  for (int t = 0; t < 200; ++t) {
    world.controlTick();
    for (const auto& p : world.poses()) {
      ASSERT_GE(p.x, r - kSkin);
      ASSERT_LE(p.x, 20.0 - r + kSkin);
      ASSERT_GE(p.y, r - kSkin);
      ASSERT_LE(p.y, 20.0 - r + kSkin);
    }
  }
  // They got there: pressed against the wall they drove into.
  EXPECT_NEAR(world.poses()[0].x, 20.0 - r, kSkin);
  EXPECT_NEAR(world.poses()[1].y, 20.0 - r, kSkin);
}

TEST_P(Collisions, HeadOnRobotsDoNotPassThroughEachOther) {
  const double speed = GetParam();
  Scenario s = testing::smallArena({{6.0, 10.0}, {14.0, 10.0}});
  s.sheep.robot.max_wheel_speed = speed;
  s.sheep.robot.max_wheel_accel = 100.0;
  World world(s);
  world.setPose(0, {6.0, 10.0, 0.0});
  world.setPose(1, {14.0, 10.0, std::numbers::pi});
  testing::driveAll(world, {speed, 0.0});
  for (int t = 0; t < 100; ++t) {
    world.controlTick();
    const auto a = world.poses()[0], b = world.poses()[1];
    ASSERT_LT(a.x, b.x) << "tick " << t;
    // Closing at 2 * 5 m/s, Box2D's position correction lets the bodies overlap a few cm
    // for a step or two before it pushes them apart: never more than a quarter radius.
    ASSERT_GE(std::hypot(a.x - b.x, a.y - b.y), 2 * s.sheep.robot.radius - 0.05) << "tick " << t;
  }
}

TEST_P(Collisions, ObstaclesAndMapBoxesStopRobots) {
  const double speed = GetParam();
  Scenario s = testing::smallArena({{2.0, 5.0}, {2.0, 10.0}, {2.0, 15.0}});
  s.sheep.robot.max_wheel_speed = speed;
  s.sheep.robot.max_wheel_accel = 100.0;
  ObstacleConfig box;  // thin wall at x = 8
  box.type = ObstacleShape::Rectangle;
  box.centre = {8.0, 5.0};
  box.size = {0.05, 3.0};
  ObstacleConfig disc;
  disc.type = ObstacleShape::Circle;
  disc.centre = {8.0, 10.0};
  disc.radius = 0.5;
  ObstacleConfig poly;
  poly.type = ObstacleShape::Polygon;
  poly.points = {{8.0, 14.0}, {9.0, 15.0}, {8.0, 16.0}};
  s.world.obstacles = {box, disc, poly};
  World world(s);
  for (int i = 0; i < 3; ++i) world.setPose(i, {2.0, 5.0 + 5.0 * i, 0.0});
  testing::driveAll(world, {speed, 0.0});
  const double r = s.sheep.robot.radius;
  for (int t = 0; t < 150; ++t) world.controlTick();
  EXPECT_NEAR(world.poses()[0].x, 8.0 - 0.025 - r, kSkin);
  EXPECT_NEAR(world.poses()[1].x, 8.0 - 0.5 - r, kSkin);
  EXPECT_NEAR(world.poses()[2].x, 8.0 - r, kSkin);
}

INSTANTIATE_TEST_SUITE_P(Speeds, Collisions, ::testing::Values(1.0, 5.0));

TEST(Collisions, CrowdPressedIntoACornerKeepsBodiesApart) {
  std::vector<flockid::Vec2> at;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) at.push_back({5.0 + 0.8 * i, 5.0 + 0.8 * j});
  Scenario s = testing::smallArena(at);
  World world(s);
  for (int i = 0; i < 100; ++i) world.setPose(i, {at[static_cast<std::size_t>(i)].x, at[static_cast<std::size_t>(i)].y, std::numbers::pi * 1.25});
  testing::driveAll(world, {1.0, 0.0});
  for (int t = 0; t < 150; ++t) world.controlTick();
  const auto poses = world.poses();
  double closest = 1e9;
  for (std::size_t a = 0; a < poses.size(); ++a)
    for (std::size_t b = a + 1; b < poses.size(); ++b)
      closest = std::min(closest, std::hypot(poses[a].x - poses[b].x, poses[a].y - poses[b].y));
  // Pressed hard, Box2D lets bodies sink by a few of its slops, never through.
  EXPECT_GT(closest, 2 * s.sheep.robot.radius - 0.1);
  for (const auto& p : poses) {
    EXPECT_GT(p.x, 0.0);
    EXPECT_GT(p.y, 0.0);
  }
}

}  // namespace
}  // namespace sim
