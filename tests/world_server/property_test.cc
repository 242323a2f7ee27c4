// Invariants over thousands of random ticks: bodies never overlap walls,
// the boundary or each other, never leave the arena; the plant count stays
// that of the season; no plant sits in a wall; sensors stay in [0, 1].

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

#include "world_server/geometry.h"
#include "world_server/trig.h"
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

TEST(WorldPropertyTest, ResultsDoNotDependOnTheGridCell) {
  // The same worlds under grid cells that divide the arena and that do not,
  // finer and coarser than the default, through all three seasons: every
  // tick the same state and the same sensors, bit for bit.
  WorldDef def;
  def.seed = 23;
  def.schedule = {{0, 1}, {1000, 2}, {2000, 3}};
  std::vector<World> worlds;
  for (double cell : {def.grid_cell, 7.3, 13.7, 32.0, 64.0, 150.0}) {
    WorldDef d = def;
    d.grid_cell = cell;
    worlds.emplace_back(d);
  }
  Rng rng(9, 41);
  for (int t = 0; t < 3000; ++t) {
    const std::vector<Motor> m = wild_motors(rng, def.robot_count);
    for (World& w : worlds) w.step(m);
    for (size_t k = 1; k < worlds.size(); ++k) {
      ASSERT_EQ(worlds[k].state_hash(), worlds[0].state_hash())
          << "grid cell " << worlds[k].def().grid_cell << ", tick " << worlds[0].tick();
      ASSERT_EQ(0, std::memcmp(worlds[k].sensors().data(), worlds[0].sensors().data(),
                               worlds[0].sensors().size() * sizeof(Sensors)))
          << "grid cell " << worlds[k].def().grid_cell << ", tick " << worlds[0].tick();
    }
  }
  EXPECT_GT(worlds[0].total_plants_eaten(), 0u);
  EXPECT_GT(worlds[0].total_collisions(), 0u);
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

// The smell sensor and the eat phase take shortcuts through the grid and
// through what the last tick saw; both must give exactly what a scan of
// every plant gives: the same smell bits, and no plant left under a body.
TEST(WorldPropertyTest, SmellAndEatingMatchAScanOfEveryPlant) {
  WorldDef def;
  def.seed = 17;
  def.schedule = {{0, 1}, {1000, 2}, {2000, 3}};
  World w(def);
  const double r = def.body.diameter / 2.0;
  const double reach = r + def.body.smell_range;
  const double eat = r + def.plants.radius;
  Rng rng(17, 5);
  for (int t = 0; t < 3000; ++t) {
    w.step(testing::random_motors(rng, def.robot_count, 2.5));
    for (size_t i = 0; i < w.poses().size(); ++i) {
      const Vec2 p{w.poses()[i].x, w.poses()[i].y};
      double d2 = reach * reach;
      for (const Vec2& q : w.plants()) {
        const double e = geom::norm2(q - p);
        d2 = std::min(d2, e);
        ASSERT_GE(e, eat * eat) << "a plant left under robot " << i << " after tick " << w.tick();
      }
      const float want =
          d2 >= reach * reach
              ? 1.0f
              : static_cast<float>(std::min(std::max((std::sqrt(d2) - r) * (1.0 / def.body.smell_range), 0.0), 1.0));
      ASSERT_EQ(w.sensors()[i][kSmell], want) << "robot " << i << " after tick " << w.tick();
    }
  }
  EXPECT_GT(w.total_plants_eaten(), 0u);
}

// Every robot's smell value must be the one a scan of every plant gives.
::testing::AssertionResult SmellMatchesAScan(const World& w) {
  const WorldDef& def = w.def();
  const double r = def.body.diameter / 2.0;
  const double reach = r + def.body.smell_range;
  for (size_t i = 0; i < w.poses().size(); ++i) {
    const Vec2 p{w.poses()[i].x, w.poses()[i].y};
    double d2 = reach * reach;
    for (const Vec2& q : w.plants()) d2 = std::min(d2, geom::norm2(q - p));
    const float want =
        d2 >= reach * reach
            ? 1.0f
            : static_cast<float>(std::min(std::max((std::sqrt(d2) - r) * (1.0 / def.body.smell_range), 0.0), 1.0));
    if (w.sensors()[i][kSmell] != want) {
      return ::testing::AssertionFailure() << "robot " << i << " after tick " << w.tick() << ": smell "
                                           << w.sensors()[i][kSmell] << ", a scan gives " << want;
    }
  }
  return ::testing::AssertionSuccess();
}

// The smell search is skipped while a robot's nearest plant provably stays
// nearest (a bound kept from its last search, lowered as plants are
// redrawn). Plants and poses replaced from outside, copies, crowds, fast
// bodies and every season must still give the bits of a scan.
TEST(WorldPropertyTest, SmellSkipMatchesAScanAfterReplacementsAndCopies) {
  WorldDef def;
  def.seed = 29;
  def.robot_count = 100;
  def.schedule = {{0, 2}, {700, 1}, {1400, 3}};
  World w(def);
  WorldDef other_def = def;
  other_def.seed = 31;
  const World other(other_def);  // a source of valid plant spots
  Rng rng(29, 7);
  for (int t = 0; t < 2100; ++t) {
    w.step(testing::random_motors(rng, def.robot_count, 2.5));
    ASSERT_TRUE(SmellMatchesAScan(w));
    if (t % 500 == 250) {
      // Fewer plants, elsewhere: indices the last searches kept vanish.
      std::vector<Vec2> plants(other.plants().begin(), other.plants().begin() + other.plants().size() / 3);
      ASSERT_EQ(w.set_plants(plants), "");
      ASSERT_TRUE(SmellMatchesAScan(w));
    }
    if (t % 500 == 400) {
      ASSERT_EQ(w.set_poses(other.poses()), "");  // everyone jumps
      ASSERT_TRUE(SmellMatchesAScan(w));
      World copy = w;  // a copy carries the bounds along
      copy.step(testing::random_motors(rng, def.robot_count, 2.5));
      ASSERT_TRUE(SmellMatchesAScan(copy));
    }
  }
  EXPECT_GT(w.total_plants_eaten(), 0u);
}

// The move phase takes its candidate walls and bodies from the last sense's
// lists; a sweep against every wall and every body must give the same bits.
TEST(WorldPropertyTest, MovesMatchASweepAgainstEveryWallAndBody) {
  WorldDef def;
  def.seed = 21;
  def.robot_count = 150;  // crowded: many contacts
  World w(def);
  const BodyDef& b = def.body;
  const double r = b.diameter / 2.0, skin = b.contact_skin;
  const double wmax = b.max_turn_deg * std::numbers::pi / 180.0;
  const double inv_axle = 1.0 / b.diameter;
  std::vector<geom::Seg> segs;
  for (const WallSegment& s : all_segments(def.arena)) segs.push_back(geom::make_seg(s.a, s.b, false));
  Rng rng(21, 3);
  uint64_t contacts = 0;
  for (int t = 0; t < 1500; ++t) {
    const std::vector<Motor> motors = testing::random_motors(rng, def.robot_count, 2.5);
    std::vector<Pose> want = w.poses();
    for (size_t i = 0; i < want.size(); ++i) {
      const double left = std::clamp(static_cast<double>(motors[i].left), -b.max_speed, b.max_speed);
      const double right = std::clamp(static_cast<double>(motors[i].right), -b.max_speed, b.max_speed);
      const double v = 0.5 * (left + right);
      const double turn = std::clamp((right - left) * inv_axle, -wmax, wmax);
      Pose& ps = want[i];
      if (turn != 0.0) {
        double h = ps.heading + turn;
        if (h >= std::numbers::pi) h -= 2.0 * std::numbers::pi;
        if (h < -std::numbers::pi) h += 2.0 * std::numbers::pi;
        ps.heading = h;
      }
      if (v == 0.0) continue;
      const Vec2 p{ps.x, ps.y};
      const Vec2 d = v * geom::cos_sin(ps.heading);
      double tc = 1.0;
      for (const geom::Seg& s : segs) tc = std::min(tc, geom::sweep_point_capsule(p, d, s, r + skin));
      for (size_t j = 0; j < want.size(); ++j) {
        if (j != i) tc = std::min(tc, geom::sweep_point_circle(p, d, {want[j].x, want[j].y}, 2.0 * r + skin));
      }
      if (tc < 1.0) ++contacts;
      if (tc <= 0.0) continue;
      const Vec2 np = p + tc * d;
      bool clear = true;
      for (const geom::Seg& s : segs) clear &= geom::dist2_point_seg(np, s) >= r * r;
      for (size_t j = 0; j < want.size(); ++j) {
        if (j != i) clear &= geom::norm2(Vec2{want[j].x, want[j].y} - np) >= 4.0 * r * r;
      }
      if (!clear) continue;
      ps.x = np.x;
      ps.y = np.y;
    }
    w.step(motors);
    for (size_t i = 0; i < want.size(); ++i) {
      ASSERT_EQ(w.poses()[i].x, want[i].x) << "robot " << i << " at tick " << w.tick();
      ASSERT_EQ(w.poses()[i].y, want[i].y) << "robot " << i << " at tick " << w.tick();
      ASSERT_EQ(w.poses()[i].heading, want[i].heading) << "robot " << i << " at tick " << w.tick();
    }
  }
  EXPECT_EQ(contacts, w.total_collisions());
  EXPECT_GT(contacts, 1000u);
}

}  // namespace
}  // namespace swarm::world
