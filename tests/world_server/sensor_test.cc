// Ray and smell sensors against hand-worked cases (docs/design.md, "The robot and the world": values in
// [0, 1], 0 = touching, 1 = nothing within range; distances from the body's
// surface). Robot radius 4.5, ray range 14, plant radius 4, smell range 128.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "world_server/world.h"
#include "world_test_util.h"

namespace swarm::world {
namespace {

using testing::tiny_def;

constexpr double kR = 4.5;
constexpr double kRange = 14.0;
constexpr float kTol = 1e-6f;

float prox(const World& w, int robot, int ray) { return w.sensors()[robot][kProximityFirst + ray]; }
float plant_ray(const World& w, int robot, int ray) { return w.sensors()[robot][kPlantRayFirst + ray]; }
float expected(double along_from_centre) { return static_cast<float>((along_from_centre - kR) / kRange); }

// Robot at (50, 100) facing +x, a wall along x = 60.
World robot_facing_wall() {
  WorldDef def = tiny_def(1);
  def.arena.walls = {{{60, 20}, {60, 180}}};
  World w(def);
  EXPECT_EQ(w.set_poses(std::vector<Pose>{{50, 100, 0}}), "");
  EXPECT_EQ(w.set_plants({}), "");
  return w;
}

TEST(WorldRayTest, ProximityRayHitsWallAtKnownDistance) {
  const World w = robot_facing_wall();
  EXPECT_NEAR(prox(w, 0, 2), expected(10.0), kTol);                // straight ahead: 10 away
  EXPECT_NEAR(prox(w, 0, 1), expected(10.0 * std::sqrt(2.0)), kTol);  // -45: 14.14
  EXPECT_NEAR(prox(w, 0, 3), expected(10.0 * std::sqrt(2.0)), kTol);  // +45
  EXPECT_EQ(prox(w, 0, 0), 1.0f);  // -90 and +90 run parallel to the wall
  EXPECT_EQ(prox(w, 0, 4), 1.0f);
}

TEST(WorldRayTest, PositiveRayAnglesLookLeftOfTheHeading) {
  WorldDef def = tiny_def(1);
  def.arena.walls = {{{20, 60}, {180, 60}}};  // y = 60, left of a robot facing +x at y = 50
  World w(def);
  ASSERT_EQ(w.set_poses(std::vector<Pose>{{100, 50, 0}}), "");
  EXPECT_NEAR(prox(w, 0, 4), expected(10.0), kTol);  // +90
  EXPECT_EQ(prox(w, 0, 0), 1.0f);                    // -90 looks at y = 0, 50 away
}

TEST(WorldRayTest, ProximityRaySeesBoundaryWall) {
  World w(tiny_def(1));
  ASSERT_EQ(w.set_poses(std::vector<Pose>{{12, 100, std::numbers::pi}}), "");  // facing -x, wall x = 0
  EXPECT_NEAR(prox(w, 0, 2), expected(12.0), kTol);
}

TEST(WorldRayTest, ProximityRayBlockedByNearerRobot) {
  WorldDef def = tiny_def(2);
  def.arena.walls = {{{70, 20}, {70, 180}}};
  World w(def);
  // Robot 1's centre 10 ahead of robot 0: its surface at 5.5 from 0's centre.
  ASSERT_EQ(w.set_poses(std::vector<Pose>{{50, 100, 0}, {60, 100, std::numbers::pi}}), "");
  EXPECT_NEAR(prox(w, 0, 2), expected(10.0 - kR), kTol);
  EXPECT_NEAR(prox(w, 1, 2), expected(10.0 - kR), kTol);  // and robot 1 sees robot 0
  EXPECT_NEAR(prox(w, 0, 2), 1.0f / 14.0f, kTol);
}

TEST(WorldRayTest, TouchingRobotReadsZero) {
  World w(tiny_def(2));
  ASSERT_EQ(w.set_poses(std::vector<Pose>{{50, 100, 0}, {59, 100, 0}}), "");  // exactly touching
  EXPECT_NEAR(prox(w, 0, 2), 0.0f, kTol);
}

TEST(WorldRayTest, ProximityRayIgnoresPlants) {
  World w(tiny_def(1));
  ASSERT_EQ(w.set_poses(std::vector<Pose>{{50, 100, 0}}), "");
  ASSERT_EQ(w.set_plants(std::vector<Vec2>{{60, 100}}), "");
  EXPECT_EQ(prox(w, 0, 2), 1.0f);
  EXPECT_NEAR(plant_ray(w, 0, 2), expected(10.0 - 4.0), kTol);
}

TEST(WorldRayTest, PlantRayIgnoresWalls) {
  World w = robot_facing_wall();
  // Plant behind the wall (x = 60), 16 ahead: the ray enters its disc at 12.
  ASSERT_EQ(w.set_plants(std::vector<Vec2>{{66, 100}}), "");
  EXPECT_NEAR(plant_ray(w, 0, 2), expected(12.0), kTol);
  EXPECT_NEAR(prox(w, 0, 2), expected(10.0), kTol);  // the wall is still seen
}

TEST(WorldRayTest, PlantRayHitsPlantPassingWithinItsRadius) {
  World w(tiny_def(1));
  ASSERT_EQ(w.set_poses(std::vector<Pose>{{50, 100, 0}}), "");
  // 3 off the ray, 16 ahead: entry at 16 - sqrt(4^2 - 3^2).
  ASSERT_EQ(w.set_plants(std::vector<Vec2>{{66, 103}}), "");
  EXPECT_NEAR(plant_ray(w, 0, 2), expected(16.0 - std::sqrt(7.0)), kTol);
  // 5 off the ray: missed by every ray.
  ASSERT_EQ(w.set_plants(std::vector<Vec2>{{66, 105}}), "");
  for (int j = 0; j < kRayCount; ++j) EXPECT_EQ(plant_ray(w, 0, j), 1.0f) << "ray " << j;
}

TEST(WorldRayTest, NearerPlantHidesFartherOneOnTheSameRay) {
  World w(tiny_def(1));
  ASSERT_EQ(w.set_poses(std::vector<Pose>{{50, 100, 0}}), "");
  ASSERT_EQ(w.set_plants(std::vector<Vec2>{{68, 100}, {62, 100}}), "");
  EXPECT_NEAR(plant_ray(w, 0, 2), expected(12.0 - 4.0), kTol);
}

TEST(WorldSmellTest, SmellPicksTheNearestPlant) {
  World w(tiny_def(1));
  ASSERT_EQ(w.set_poses(std::vector<Pose>{{50, 100, 0}}), "");
  ASSERT_EQ(w.set_plants(std::vector<Vec2>{{50, 170}, {100, 100}, {20, 20}}), "");  // 70, 50, 85.4
  EXPECT_NEAR(w.sensors()[0][kSmell], static_cast<float>((50.0 - kR) / 128.0), kTol);
}

TEST(WorldSmellTest, SmellSearchesEveryDirectionAndFarCells) {
  // The nearest plant is many grid cells away, behind and below the robot.
  WorldDef def = tiny_def(1, 400.0);
  World w(def);
  ASSERT_EQ(w.set_poses(std::vector<Pose>{{300, 300, 0}}), "");
  ASSERT_EQ(w.set_plants(std::vector<Vec2>{{210, 250}, {300, 180}}), "");  // 102.96, 120
  EXPECT_NEAR(w.sensors()[0][kSmell], static_cast<float>((std::hypot(90.0, 50.0) - kR) / 128.0), kTol);
}

TEST(WorldSmellTest, ValuesOutsideRangeReadOne) {
  World w(tiny_def(1, 400.0));
  ASSERT_EQ(w.set_poses(std::vector<Pose>{{100, 200, 0}}), "");
  // One plant just beyond smell range (128 from the surface), far from every ray.
  ASSERT_EQ(w.set_plants(std::vector<Vec2>{{100 + kR + 128.5, 200}}), "");
  for (int j = 0; j < kSensorCount; ++j) EXPECT_EQ(w.sensors()[0][j], 1.0f) << "sensor " << j;
  // Just inside: 127 from the surface.
  ASSERT_EQ(w.set_plants(std::vector<Vec2>{{100 + kR + 127.0, 200}}), "");
  EXPECT_NEAR(w.sensors()[0][kSmell], 127.0f / 128.0f, kTol);
  // A plant ray target just beyond ray range (entry at 14.5 from the surface).
  ASSERT_EQ(w.set_plants(std::vector<Vec2>{{100 + kR + 14.5 + 4.0, 200}}), "");
  EXPECT_EQ(plant_ray(w, 0, 2), 1.0f);
}

TEST(WorldSmellTest, NoPlantsMeansSmellOne) {
  World w(tiny_def(1));
  ASSERT_EQ(w.set_plants({}), "");
  EXPECT_EQ(w.sensors()[0][kSmell], 1.0f);
}

TEST(WorldSensorTest, SensorsOfTheInitialStateAreReadyAfterConstruction) {
  World w{WorldDef{}};
  ASSERT_EQ(w.sensors().size(), 50u);
  bool any_below_one = false;
  for (const Sensors& s : w.sensors()) {
    for (float v : s) {
      EXPECT_GE(v, 0.0f);
      EXPECT_LE(v, 1.0f);
      any_below_one |= v < 1.0f;
    }
  }
  EXPECT_TRUE(any_below_one);
}

}  // namespace
}  // namespace swarm::world
