// Differential drive and collision response (phase_motors.cc, phase_move.cc).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "world_server/world.h"
#include "world_test_util.h"

namespace swarm::world {
namespace {

using testing::tiny_def;

constexpr double kDeg = std::numbers::pi / 180.0;

World one_robot_at(Pose p, WorldDef def = tiny_def(1)) {
  World w(def);
  EXPECT_EQ(w.set_poses(std::vector<Pose>{p}), "");
  EXPECT_EQ(w.set_plants({}), "");
  return w;
}

TEST(WorldMotionTest, FullSpeedForwardMovesMaxSpeedPerTick) {
  World w = one_robot_at({50, 100, 0});
  w.step(std::vector<Motor>{{2.0f, 2.0f}});
  EXPECT_DOUBLE_EQ(w.poses()[0].x, 52.0);
  EXPECT_DOUBLE_EQ(w.poses()[0].y, 100.0);
  EXPECT_EQ(w.tick(), 1u);
  EXPECT_EQ(w.collisions()[0], 0u);
}

TEST(WorldMotionTest, MotorsBeyondMaxSpeedAreClamped) {
  World w = one_robot_at({50, 100, 0});
  w.step(std::vector<Motor>{{100.0f, 1e30f}});
  EXPECT_DOUBLE_EQ(w.poses()[0].x, 52.0);
  w.step(std::vector<Motor>{{-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()}});
  EXPECT_DOUBLE_EQ(w.poses()[0].x, 50.0);
}

TEST(WorldMotionTest, NanMotorsCountAsZero) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  World w = one_robot_at({50, 100, 0});
  w.step(std::vector<Motor>{{nan, nan}});
  EXPECT_EQ(w.poses()[0], (Pose{50, 100, 0}));
  // left NaN -> 0, right 2: forward 1, turn clamped to +8 degrees.
  w.step(std::vector<Motor>{{nan, 2.0f}});
  EXPECT_DOUBLE_EQ(w.poses()[0].heading, 8.0 * kDeg);
  EXPECT_NEAR(w.poses()[0].x, 50.0 + std::cos(8.0 * kDeg), 1e-12);
  EXPECT_NEAR(w.poses()[0].y, 100.0 + std::sin(8.0 * kDeg), 1e-12);
}

TEST(WorldMotionTest, SpinInPlaceTurnsAtMostMaxTurn) {
  World w = one_robot_at({50, 100, 0});
  w.step(std::vector<Motor>{{-2.0f, 2.0f}});  // (r - l) / d = 4/9 rad would be 25 degrees
  EXPECT_DOUBLE_EQ(w.poses()[0].heading, 8.0 * kDeg);
  EXPECT_DOUBLE_EQ(w.poses()[0].x, 50.0);
  w.step(std::vector<Motor>{{2.0f, -2.0f}});
  w.step(std::vector<Motor>{{2.0f, -2.0f}});
  EXPECT_NEAR(w.poses()[0].heading, -8.0 * kDeg, 1e-15);  // clockwise is negative
}

TEST(WorldMotionTest, SmallDifferentialTurnsByWheelDifferenceOverDiameter) {
  World w = one_robot_at({50, 100, 0});
  w.step(std::vector<Motor>{{1.5f, 2.0f}});
  EXPECT_NEAR(w.poses()[0].heading, 0.5 / 9.0, 1e-15);
  EXPECT_NEAR(w.poses()[0].x, 50.0 + 1.75 * std::cos(0.5 / 9.0), 1e-12);
}

TEST(WorldMotionTest, HeadingStaysWrappedToMinusPiPi) {
  World w = one_robot_at({100, 100, 3.1});
  for (int t = 0; t < 100; ++t) {
    w.step(std::vector<Motor>{{-2.0f, 2.0f}});
    EXPECT_GE(w.poses()[0].heading, -std::numbers::pi);
    EXPECT_LT(w.poses()[0].heading, std::numbers::pi);
  }
}

TEST(WorldMotionTest, RobotWithoutMotorEntryStandsStill) {
  World w(tiny_def(2));
  ASSERT_EQ(w.set_poses(std::vector<Pose>{{50, 50, 0}, {100, 100, 0}}), "");
  w.step(std::vector<Motor>{{2.0f, 2.0f}});  // only robot 0 commanded
  EXPECT_DOUBLE_EQ(w.poses()[0].x, 52.0);
  EXPECT_EQ(w.poses()[1], (Pose{100, 100, 0}));
}

TEST(WorldCollisionTest, DrivingIntoAWallStopsAtContact) {
  WorldDef def = tiny_def(1);
  def.arena.walls = {{{60, 20}, {60, 180}}};
  World w = one_robot_at({50, 100, 0}, def);
  for (int t = 0; t < 10; ++t) w.step(std::vector<Motor>{{2.0f, 2.0f}});
  const double x = w.poses()[0].x;
  EXPECT_LE(x, 60.0 - 4.5);
  EXPECT_NEAR(x, 60.0 - 4.5, 1e-5);
  // Ticks 1-2 move freely (to 54), tick 3 is cut (54 -> 55.5); 4..10 push.
  EXPECT_EQ(w.collisions()[0], 8u);
  EXPECT_EQ(w.total_collisions(), 8u);
  EXPECT_DOUBLE_EQ(w.poses()[0].y, 100.0);  // cut, not slid
}

TEST(WorldCollisionTest, GrazingAWallEndDoesNotPassThroughIt) {
  WorldDef def = tiny_def(1);
  def.arena.walls = {{{60, 20}, {60, 100}}};  // ends at y = 100
  World w = one_robot_at({50, 103, 0}, def);   // 3 above the end: the body hits the end cap
  for (int t = 0; t < 20; ++t) w.step(std::vector<Motor>{{2.0f, 2.0f}});
  EXPECT_LT(w.poses()[0].x, 60.0);
  EXPECT_GE(testing::dist_point_segment({w.poses()[0].x, w.poses()[0].y}, {60, 20}, {60, 100}), 4.5);
}

TEST(WorldCollisionTest, RobotsStopAtContactWithEachOther) {
  World w(tiny_def(2));
  ASSERT_EQ(w.set_poses(std::vector<Pose>{{50, 100, 0}, {70, 100, std::numbers::pi}}), "");
  for (int t = 0; t < 20; ++t) w.step(std::vector<Motor>{{2.0f, 2.0f}, {2.0f, 2.0f}});
  const double gap = w.poses()[1].x - w.poses()[0].x;
  EXPECT_GE(gap, 9.0);
  EXPECT_NEAR(gap, 9.0, 1e-5);
  EXPECT_GT(w.collisions()[0], 0u);
  EXPECT_GT(w.collisions()[1], 0u);
}

TEST(WorldCollisionTest, RobotCannotLeaveTheArena) {
  World w = one_robot_at({10, 10, -3.0 * std::numbers::pi / 4.0});  // facing the corner
  for (int t = 0; t < 50; ++t) w.step(std::vector<Motor>{{2.0f, 2.0f}});
  EXPECT_GE(w.poses()[0].x, 4.5);
  EXPECT_GE(w.poses()[0].y, 4.5);
}

TEST(WorldEatTest, RobotEatsEveryPlantItsBodyOverlapsAndTheyRespawn) {
  World w(tiny_def(1));
  ASSERT_EQ(w.set_poses(std::vector<Pose>{{50, 100, 0}}), "");
  // Overlapping: centre distance < 4.5 + 4. The third is just out of reach.
  ASSERT_EQ(w.set_plants(std::vector<Vec2>{{55, 100}, {50, 108}, {50, 91.4}}), "");
  w.step(std::vector<Motor>{{0.0f, 0.0f}});
  EXPECT_EQ(w.plants_eaten()[0], 2);
  EXPECT_EQ(w.total_plants_eaten(), 2u);
  EXPECT_EQ(w.plants().size(), 3u);
  EXPECT_EQ(w.plants()[2], (Vec2{50, 91.4}));
  for (int k = 0; k < 2; ++k) {  // the replacements keep off the robot
    const double dx = w.plants()[k].x - 50, dy = w.plants()[k].y - 100;
    EXPECT_GE(std::hypot(dx, dy), 8.5);
  }
  w.step(std::vector<Motor>{{0.0f, 0.0f}});
  EXPECT_EQ(w.plants_eaten()[0], 0);
  EXPECT_EQ(w.plants_eaten_total()[0], 2u);
}

TEST(WorldEatTest, APlantUnderTwoRobotsGoesToTheLowerIndex) {
  World w(tiny_def(2));
  ASSERT_EQ(w.set_poses(std::vector<Pose>{{50, 100, 0}, {60, 100, 0}}), "");
  ASSERT_EQ(w.set_plants(std::vector<Vec2>{{55, 100}}), "");
  w.step(std::vector<Motor>{});
  EXPECT_EQ(w.plants_eaten()[0], 1);
  EXPECT_EQ(w.plants_eaten()[1], 0);
}

}  // namespace
}  // namespace swarm::world
