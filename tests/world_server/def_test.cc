// validate() refuses bad defs with a reason a person can act on.

#include <gtest/gtest.h>

#include <stdexcept>

#include "world_server/world.h"

namespace swarm::world {
namespace {

bool mentions(const std::string& why, const std::string& what) { return why.find(what) != std::string::npos; }

TEST(WorldDefTest, DefaultDefIsValid) {
  EXPECT_TRUE(validate(WorldDef{}).ok());
  const WorldDef def;
  EXPECT_EQ(def.robot_count, 50);
  EXPECT_EQ(def.arena.width, 1024.0);
  EXPECT_EQ(def.arena.height, 536.0);
  EXPECT_FALSE(def.arena.boxes.empty());
  EXPECT_EQ(def.body.diameter, 9.0);
  EXPECT_EQ(def.body.max_speed, 2.0);
  EXPECT_EQ(def.body.max_turn_deg, 8.0);
  EXPECT_EQ(def.body.proximity_range, 14.0);
  EXPECT_EQ(def.body.smell_range, 128.0);
  EXPECT_EQ(def.plants.radius, 4.0);
}

TEST(WorldDefTest, RejectsBadRobotCount) {
  WorldDef def;
  def.robot_count = 0;
  EXPECT_TRUE(mentions(to_string(validate(def)), "robot_count must be >= 1"));
}

TEST(WorldDefTest, RejectsBadSchedules) {
  WorldDef def;
  def.schedule = {};
  EXPECT_TRUE(mentions(to_string(validate(def)), "schedule"));
  def.schedule = {{5, 1}};
  EXPECT_TRUE(mentions(to_string(validate(def)), "schedule must start at tick 0"));
  def.schedule = {{0, 1}, {10, 4}};
  EXPECT_TRUE(mentions(to_string(validate(def)), "season must be 1, 2 or 3"));
  def.schedule = {{0, 1}, {10, 2}, {10, 3}};
  EXPECT_TRUE(mentions(to_string(validate(def)), "increase"));
}

TEST(WorldDefTest, RejectsAnArenaTooSmallForTheRobots) {
  WorldDef def;
  def.robot_count = 5000;
  EXPECT_TRUE(mentions(to_string(validate(def)), "arena too small for 5000 robots"));
  def.robot_count = 2;
  def.arena = ArenaDef{20, 20, {}, {}};
  EXPECT_TRUE(mentions(to_string(validate(def)), "arena too small"));
}

TEST(WorldDefTest, RejectsBadGeometryAndBodies) {
  WorldDef def;
  def.arena.boxes.push_back({10, 10, 5, 20});
  EXPECT_TRUE(mentions(to_string(validate(def)), "arena.boxes["));
  def = WorldDef{};
  def.arena.walls.push_back({{10, 10}, {10, 10}});
  EXPECT_TRUE(mentions(to_string(validate(def)), "arena.walls["));
  def = WorldDef{};
  def.arena.walls.push_back({{10, 10}, {2000, 10}});
  EXPECT_TRUE(mentions(to_string(validate(def)), "inside the arena"));
  def = WorldDef{};
  def.body.diameter = -1;
  EXPECT_TRUE(mentions(to_string(validate(def)), "diameter"));
  def = WorldDef{};
  def.body.max_turn_deg = 270;
  EXPECT_TRUE(mentions(to_string(validate(def)), "max_turn_deg"));
  def = WorldDef{};
  def.plants.band_width = 2;
  EXPECT_TRUE(mentions(to_string(validate(def)), "band_width"));
  def = WorldDef{};
  def.grid_cell = 0;
  EXPECT_TRUE(mentions(to_string(validate(def)), "grid_cell"));
}

TEST(WorldDefTest, Season3NeedsInteriorWalls) {
  WorldDef def;
  def.arena = ArenaDef{500, 500, {}, {}};
  def.schedule = {{0, 3}};
  EXPECT_TRUE(mentions(to_string(validate(def)), "season 3"));
  def.schedule = {{0, 1}};
  EXPECT_TRUE(validate(def).ok());
}

TEST(WorldDefTest, ConstructorThrowsTheReason) {
  WorldDef def;
  def.robot_count = -3;
  try {
    World w(def);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(mentions(e.what(), "robot_count"));
  }
}

TEST(WorldDefTest, DefHashTellsDefsApart) {
  WorldDef a, b;
  EXPECT_EQ(def_hash(a), def_hash(b));
  b.plants.patch_radius += 1;
  EXPECT_NE(def_hash(a), def_hash(b));
}

TEST(WorldDefTest, DefHashIgnoresTheGridCell) {
  // The grid changes only the work done (WorldPropertyTest.
  // ResultsDoNotDependOnTheGridCell): a checkpoint resumes under any cell.
  WorldDef a, b;
  b.grid_cell = 13.7;
  EXPECT_EQ(def_hash(a), def_hash(b));
}

}  // namespace
}  // namespace swarm::world
