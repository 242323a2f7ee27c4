// The spatial grid against brute force: the cells a query visits are exactly
// the occupied cells of its range, in row-major order, for arenas one mask
// word wide (up to 64 cells, the default) and wider; cell indices clamp.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/rng.h"
#include "world_server/grid.h"

namespace swarm::world::detail {
namespace {

struct Scene {
  Grid grid;
  std::vector<Vec2> robots, plants;
};

// A grid over a width x height arena (no walls) holding random robots and
// plants, some moved once so that lists and masks have been updated.
Scene random_scene(Rng& rng, double width, double height, int robots, int plants) {
  Scene s;
  ArenaDef arena{width, height, {}, {}};
  s.grid.build(arena, 32.0, {}, 20.0, robots, plants);
  auto point = [&] { return Vec2{rng.uniform(0.0, width), rng.uniform(0.0, height)}; };
  for (int i = 0; i < robots; ++i) {
    s.robots.push_back(point());
    s.grid.robot_place(i, s.grid.cell_of(s.robots[i]));
  }
  for (int i = 0; i < plants; ++i) {
    s.plants.push_back(point());
    s.grid.plant_place(i, s.grid.cell_of(s.plants[i]));
  }
  for (int i = 0; i < robots; i += 3) {
    s.robots[i] = point();
    s.grid.robot_place(i, s.grid.cell_of(s.robots[i]));
  }
  for (int i = 0; i < plants; i += 2) {
    s.plants[i] = point();
    s.grid.plant_place(i, s.grid.cell_of(s.plants[i]));
  }
  return s;
}

// Occupied cells of the range, row-major, by counting every point.
std::vector<int> brute_cells(const Grid& g, const std::vector<Vec2>& pts, const CellRange& cr) {
  std::vector<int> count(g.cols() * g.rows(), 0);
  for (const Vec2& p : pts) ++count[g.cell_of(p)];
  std::vector<int> cells;
  for (int cy = cr.cy0; cy <= cr.cy1; ++cy) {
    for (int cx = cr.cx0; cx <= cr.cx1; ++cx) {
      if (count[cy * g.cols() + cx] > 0) cells.push_back(cy * g.cols() + cx);
    }
  }
  return cells;
}

// Every point in the visited cells, from the lists: each exactly once.
template <typename Head, typename Next>
std::vector<int> members(const std::vector<int>& cells, Head head, Next next) {
  std::vector<int> ids;
  for (int c : cells) {
    for (int32_t k = head(c); k >= 0; k = next(k)) ids.push_back(k);
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

TEST(GridTest, QueriesVisitExactlyTheOccupiedCellsOfTheirRange) {
  Rng rng(11, 0);
  // 1024 wide is 32 cells (one mask word a row); 2900 is 91 (two words).
  for (double width : {1024.0, 2900.0}) {
    for (int trial = 0; trial < 20; ++trial) {
      Scene s = random_scene(rng, width, 536.0, 60, 150);
      for (int q = 0; q < 200; ++q) {
        const Vec2 p{rng.uniform(-50.0, width + 50.0), rng.uniform(-50.0, 586.0)};
        const CellRange cr = s.grid.range(p, rng.uniform(0.0, 300.0));
        std::vector<int> robot_cells, plant_cells;
        s.grid.for_robot_cells(cr, [&](int c) { robot_cells.push_back(c); });
        s.grid.for_plant_cells(cr, [&](int c) { plant_cells.push_back(c); });
        ASSERT_EQ(robot_cells, brute_cells(s.grid, s.robots, cr)) << "width " << width;
        ASSERT_EQ(plant_cells, brute_cells(s.grid, s.plants, cr)) << "width " << width;
        // The lists of those cells hold exactly the points inside the range's cells.
        std::vector<int> want;
        for (int i = 0; i < static_cast<int>(s.plants.size()); ++i) {
          const int cx = s.grid.col_of(s.plants[i].x), cy = s.grid.row_of(s.plants[i].y);
          if (cx >= cr.cx0 && cx <= cr.cx1 && cy >= cr.cy0 && cy <= cr.cy1) want.push_back(i);
        }
        ASSERT_EQ(members(plant_cells, [&](int c) { return s.grid.plant_head(c); },
                          [&](int k) { return s.grid.plant_next(k); }),
                  want);
      }
    }
  }
}

TEST(GridTest, CellIndexTruncatesAndClampsToTheGrid) {
  Grid g;
  g.build(ArenaDef{1024.0, 536.0, {}, {}}, 32.0, {}, 20.0, 0, 0);
  ASSERT_EQ(g.cols(), 32);
  ASSERT_EQ(g.rows(), 17);
  EXPECT_EQ(g.col_of(0.0), 0);
  EXPECT_EQ(g.col_of(31.999), 0);
  EXPECT_EQ(g.col_of(32.0), 1);
  EXPECT_EQ(g.col_of(1023.9), 31);
  EXPECT_EQ(g.col_of(1024.0), 31);
  EXPECT_EQ(g.col_of(5000.0), 31);
  EXPECT_EQ(g.col_of(1e300), 31);
  EXPECT_EQ(g.col_of(-0.5), 0);
  EXPECT_EQ(g.col_of(-0.0), 0);
  EXPECT_EQ(g.col_of(-1e300), 0);
  EXPECT_EQ(g.col_of(std::numeric_limits<double>::quiet_NaN()), 0);
  EXPECT_EQ(g.row_of(535.9), 16);
  EXPECT_EQ(g.row_of(544.0), 16);
}

}  // namespace
}  // namespace swarm::world::detail
