// The three seasons' plant distributions (paper §3.1, Fig. 2) and the
// schedule that switches them.

#include <gtest/gtest.h>

#include <cmath>

#include "world_server/world.h"
#include "world_test_util.h"

namespace swarm::world {
namespace {

using testing::dist_to_interior;

WorldDef season_def(int season, int count, uint64_t seed = 1) {
  WorldDef def;
  def.seed = seed;
  def.robot_count = 1;  // keep bodies from shading the statistics
  def.schedule = {{0, season}};
  def.plants.count_season1 = def.plants.count_season2 = def.plants.count_season3 = count;
  return def;
}

double mean_nn_distance(const std::vector<Vec2>& pts) {
  double sum = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    double best = 1e300;
    for (size_t j = 0; j < pts.size(); ++j) {
      if (j != i) best = std::min(best, std::hypot(pts[i].x - pts[j].x, pts[i].y - pts[j].y));
    }
    sum += best;
  }
  return sum / static_cast<double>(pts.size());
}

TEST(WorldSeasonTest, DefaultCountsAre50And150And150) {
  for (int s = 1; s <= 3; ++s) {
    WorldDef def;
    def.schedule = {{0, s}};
    World w(def);
    EXPECT_EQ(w.plants().size(), s == 1 ? 50u : 150u) << "season " << s;
  }
}

TEST(WorldSeasonTest, Season1IsUniformOverFreeCells) {
  // Chi-square over 64-unit cells that lie wholly in free space (more than a
  // plant radius from any wall), 20,000 plants.
  const WorldDef def = season_def(1, 20000);
  World w(def);
  const double cell = 64, pr = def.plants.radius;
  const int cols = static_cast<int>(def.arena.width / cell), rows = static_cast<int>(def.arena.height / cell);
  std::vector<int> free_cell(cols * rows, 1);
  for (int cy = 0; cy < rows; ++cy) {
    for (int cx = 0; cx < cols; ++cx) {
      const double x0 = cx * cell - pr, y0 = cy * cell - pr, x1 = x0 + cell + 2 * pr, y1 = y0 + cell + 2 * pr;
      bool free = x0 >= 0 && y0 >= 0 && x1 <= def.arena.width && y1 <= def.arena.height;
      for (const Box& b : def.arena.boxes) free &= !(b.x0 < x1 && b.x1 > x0 && b.y0 < y1 && b.y1 > y0);
      for (const WallSegment& s : def.arena.walls) {
        free &= !(std::min(s.a.x, s.b.x) < x1 && std::max(s.a.x, s.b.x) > x0 && std::min(s.a.y, s.b.y) < y1 &&
                  std::max(s.a.y, s.b.y) > y0);
      }
      free_cell[cy * cols + cx] = free;
    }
  }
  std::vector<double> count(cols * rows, 0);
  double total = 0;
  int k = 0;
  for (int c = 0; c < cols * rows; ++c) k += free_cell[c];
  for (const Vec2& p : w.plants()) {
    const int cx = static_cast<int>(p.x / cell), cy = static_cast<int>(p.y / cell);
    if (cx < cols && cy < rows && free_cell[cy * cols + cx]) {
      count[cy * cols + cx] += 1;
      total += 1;
    }
  }
  ASSERT_GT(k, 30);
  const double expect = total / k;
  double chi2 = 0;
  for (int c = 0; c < cols * rows; ++c) {
    if (free_cell[c]) chi2 += (count[c] - expect) * (count[c] - expect) / expect;
  }
  const double df = k - 1;
  EXPECT_LT(chi2, df + 4.0 * std::sqrt(2.0 * df)) << "k=" << k << " expect=" << expect;
  EXPECT_GT(chi2, df - 4.0 * std::sqrt(2.0 * df));  // not suspiciously regular either
}

TEST(WorldSeasonTest, Season1NearestNeighbourDistanceMatchesUniform) {
  // Poisson points of density n/A: mean nearest-neighbour distance 0.5/sqrt(n/A)
  // (edges and walls make it a little larger).
  double sum = 0, expected = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    World w(season_def(1, 150, seed));
    sum += mean_nn_distance(w.plants());
    expected += 0.5 / std::sqrt(150.0 / (1024.0 * 536.0 * 0.9));
  }
  EXPECT_NEAR(sum / expected, 1.05, 0.15);
}

TEST(WorldSeasonTest, Season2PlantsAreClusteredInPatches) {
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    World patches(season_def(2, 150, seed));
    World uniform(season_def(1, 150, seed));
    const double ratio = mean_nn_distance(patches.plants()) / mean_nn_distance(uniform.plants());
    EXPECT_LT(ratio, 0.35) << "seed " << seed;
    ASSERT_EQ(patches.patch_centres().size(), 6u);
    for (const Vec2& p : patches.plants()) {
      double best = 1e300;
      for (const Vec2& c : patches.patch_centres()) best = std::min(best, std::hypot(p.x - c.x, p.y - c.y));
      EXPECT_LE(best, patches.def().plants.patch_radius);
    }
  }
}

TEST(WorldSeasonTest, PatchCentresAreSpreadAndDifferBetweenRunsButNotWithinOne) {
  World a(season_def(2, 150, 1)), b(season_def(2, 150, 2));
  EXPECT_NE(a.patch_centres(), b.patch_centres());
  const std::vector<Vec2>& pc = a.patch_centres();
  for (size_t i = 0; i < pc.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      EXPECT_GE(std::hypot(pc[i].x - pc[j].x, pc[i].y - pc[j].y), a.def().plants.patch_separation);
    }
  }
  const std::vector<Vec2> before = a.patch_centres();
  Rng rng(1, 1);
  for (int t = 0; t < 200; ++t) a.step(testing::random_motors(rng, 1, 2.0));
  EXPECT_EQ(a.patch_centres(), before);
}

TEST(WorldSeasonTest, Season3PlantsLieInTheBandNearInteriorWallsOnly) {
  const WorldDef def = season_def(3, 3000);
  World w(def);
  const double band = def.plants.band_width;
  // Obstacles of the default arena are >= 40 from the boundary, so a plant
  // near the boundary would show the boundary attracting plants.
  std::vector<int> per_box(def.arena.boxes.size(), 0);
  for (const Vec2& p : w.plants()) {
    const double d = dist_to_interior(def.arena, p);
    EXPECT_LE(d, band);
    EXPECT_GE(d, def.plants.radius);
    EXPECT_GT(std::min({p.x, p.y, def.arena.width - p.x, def.arena.height - p.y}), band);
    for (size_t b = 0; b < def.arena.boxes.size(); ++b) {
      const Box& bx = def.arena.boxes[b];
      if (p.x > bx.x0 - band && p.x < bx.x1 + band && p.y > bx.y0 - band && p.y < bx.y1 + band) ++per_box[b];
    }
  }
  for (size_t b = 0; b < per_box.size(); ++b) EXPECT_GT(per_box[b], 30) << "box " << b;
}

TEST(WorldSeasonTest, ScheduleSwitchesSeasonAndRedrawsPlantsAtItsTick) {
  WorldDef def;
  def.schedule = {{0, 1}, {100, 2}, {200, 3}};
  World w(def);
  std::vector<Motor> still(def.robot_count);
  EXPECT_EQ(w.season(), 1);
  for (int t = 0; t < 99; ++t) w.step(still);
  EXPECT_EQ(w.season(), 1);
  EXPECT_EQ(w.plants().size(), 50u);
  const std::vector<Sensors> before = w.sensors();
  w.step(still);  // tick 100
  EXPECT_EQ(w.tick(), 100u);
  EXPECT_EQ(w.season(), 2);
  EXPECT_EQ(w.plants().size(), 150u);
  EXPECT_NE(w.sensors(), before);  // sensed after the redraw
  for (int t = 0; t < 100; ++t) w.step(still);
  EXPECT_EQ(w.season(), 3);
  for (const Vec2& p : w.plants()) EXPECT_LE(dist_to_interior(def.arena, p), def.plants.band_width);
}

TEST(WorldSeasonTest, RespawnedPlantsFollowTheCurrentSeason) {
  // Season 3 with plants placed by hand away from walls: every plant eaten
  // comes back in the wall band.
  WorldDef def;
  def.seed = 2;
  def.robot_count = 1;
  def.schedule = {{0, 3}};
  World w(def);
  ASSERT_EQ(w.set_poses(std::vector<Pose>{{512, 270, 0}}), "");
  ASSERT_EQ(w.set_plants(std::vector<Vec2>{{514, 270}, {510, 272}}), "");  // under the robot
  w.step(std::vector<Motor>{{0, 0}});
  EXPECT_EQ(w.plants_eaten()[0], 2);
  for (const Vec2& p : w.plants()) EXPECT_LE(dist_to_interior(def.arena, p), def.plants.band_width);
}

}  // namespace
}  // namespace swarm::world
