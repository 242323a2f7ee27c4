// Invariants over thousands of random ticks: bodies never overlap walls,
// the boundary or each other, never leave the arena; the plant count stays
// that of the season; no plant sits in a wall; sensors stay in [0, 1].

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "world_server/world.h"
#include "world_test_util.h"

namespace swarm::world {
namespace {

using testing::all_segments;
using testing::dist_point_segment;
using testing::inside_box;

// Checks every invariant of the current state; returns "" or what broke.
std::string check_invariants(const World& w) {
  const WorldDef& def = w.def();
  const double r = def.body.diameter / 2.0;
  const std::vector<WallSegment> segs = all_segments(def.arena);
  const std::vector<Pose>& p = w.poses();
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2 c{p[i].x, p[i].y};
    if (!(c.x >= r && c.x <= def.arena.width - r && c.y >= r && c.y <= def.arena.height - r)) {
      return "robot " + std::to_string(i) + " outside the arena";
    }
    if (inside_box(def.arena, c)) return "robot " + std::to_string(i) + " inside a box";
    for (const WallSegment& s : segs) {
      if (dist_point_segment(c, s.a, s.b) < r - 1e-9) return "robot " + std::to_string(i) + " overlaps a wall";
    }
    for (size_t j = 0; j < i; ++j) {
      if (std::hypot(c.x - p[j].x, c.y - p[j].y) < 2 * r - 1e-9) {
        return "robots " + std::to_string(j) + " and " + std::to_string(i) + " overlap";
      }
    }
  }
  if (static_cast<int>(w.plants().size()) != plant_count(def.plants, w.season())) return "plant count changed";
  const double pr = def.plants.radius;
  for (const Vec2& q : w.plants()) {
    if (inside_box(def.arena, q)) return "plant inside a box";
    for (const WallSegment& s : segs) {
      if (dist_point_segment(q, s.a, s.b) < pr - 1e-9) return "plant overlaps a wall";
    }
  }
  for (const Sensors& s : w.sensors()) {
    for (float v : s) {
      if (!(v >= 0.0f && v <= 1.0f)) return "sensor value outside [0, 1]";
    }
  }
  return "";
}

// Random motors, some wild: beyond max speed, infinite, NaN.
std::vector<Motor> wild_motors(Rng& rng, int n) {
  std::vector<Motor> m = testing::random_motors(rng, n, 3.0);
  for (Motor& x : m) {
    const uint32_t pick = rng.below(100);
    if (pick == 0) x.left = std::numeric_limits<float>::quiet_NaN();
    if (pick == 1) x.right = std::numeric_limits<float>::infinity();
    if (pick == 2) x = {2.0f, 2.0f};
  }
  return m;
}

TEST(WorldPropertyTest, NoOverlapNoEscapeConstantPlantsUnderRandomMotors) {
  WorldDef def;  // default: 50 robots, default arena
  def.seed = 11;
  def.schedule = {{0, 1}, {1500, 2}, {3000, 3}};
  World w(def);
  ASSERT_EQ(check_invariants(w), "");
  Rng rng(5, 77);
  for (int t = 0; t < 4500; ++t) {
    w.step(wild_motors(rng, def.robot_count));
    const std::string why = check_invariants(w);
    ASSERT_EQ(why, "") << "after tick " << w.tick();
  }
  EXPECT_GT(w.total_collisions(), 0u);
  EXPECT_GT(w.total_plants_eaten(), 0u);
}

TEST(WorldPropertyTest, CrowdDrivingStraightNeverOverlaps) {
  // Many robots, all full speed ahead with a slight random curve: they pile
  // up against walls and each other.
  WorldDef def;
  def.seed = 3;
  def.robot_count = 400;
  def.schedule = {{0, 2}};
  World w(def);
  Rng rng(9, 1);
  for (int t = 0; t < 1500; ++t) {
    std::vector<Motor> m(def.robot_count);
    for (Motor& x : m) x = {2.0f, static_cast<float>(rng.uniform(1.6, 2.0))};
    w.step(m);
    if (t % 10 == 0 || t > 1400) {
      ASSERT_EQ(check_invariants(w), "") << "after tick " << w.tick();
    }
  }
  EXPECT_GT(w.total_collisions(), 10000u);
}

TEST(WorldPropertyTest, HighSpeedBodiesStillNeverPassThinWalls) {
  // Ten times the default speed: a move is longer than a diameter, so only a
  // swept test keeps bodies from tunnelling through a thin wall.
  WorldDef def;
  def.seed = 4;
  def.body.max_speed = 20.0;
  World w(def);
  Rng rng(4, 4);
  for (int t = 0; t < 1500; ++t) {
    w.step(testing::random_motors(rng, def.robot_count, 25.0));
    ASSERT_EQ(check_invariants(w), "") << "after tick " << w.tick();
  }
}

}  // namespace
}  // namespace swarm::world
