// The behaviour measures on frames made by hand: each number is one that
// can be worked out on paper.
#include "view/behaviour.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "tests/view/small_arena.h"

namespace swarm::view {
namespace {

// small_arena at `tick`, its robots' counters moved on by `k` steps: robot 0
// collides once and eats twice a step, robot 1 neither.
ArenaView frame(uint64_t tick, uint64_t k) {
  ArenaView v = test::small_arena();
  v.tick = tick;
  v.bodies[0].collisions = k;
  v.bodies[0].plants_eaten = 2 * k;
  v.bodies[0].left = v.bodies[0].right = 1;    // forwards
  v.bodies[1].left = -1;                        // turning on the spot backwards: not forwards
  v.bodies[1].right = 0.5f;
  return v;
}

TEST(BehaviourTest, CountersGiveExactRatesPerRobotTick) {
  BehaviourMeter m(100);
  for (uint64_t k = 0; k <= 4; ++k) m.add(frame(1000 + 100 * k, 10 * k));
  const auto ws = m.windows();
  ASSERT_EQ(ws.size(), 1u);
  const auto& w = ws[0];
  EXPECT_EQ(w.first_tick, 1000u);
  EXPECT_EQ(w.last_tick, 1400u);
  EXPECT_EQ(w.frames, 5u);
  EXPECT_EQ(w.robot_frames, 10u);
  // 40 collisions and 80 plants in 400 ticks of 2 robots.
  EXPECT_DOUBLE_EQ(w.collisions_per_robot_tick, 40.0 / 800);
  EXPECT_DOUBLE_EQ(w.plants_per_robot_tick, 80.0 / 800);
  EXPECT_DOUBLE_EQ(w.forward, 0.5);
}

TEST(BehaviourTest, WallDistanceNearPlantsAndSmell) {
  BehaviourMeter m(100);
  m.add(frame(0, 0));
  const auto w = m.windows().at(0);
  // Robot 0 at (85, 75): the thin wall x = 100 is 15 away; robot 1 at (30, 20):
  // that wall's end (100, 60) is nearer than the box [150, 170] x [10, 30].
  EXPECT_NEAR(w.wall_distance, (15 + std::hypot(70.0, 40.0)) / 2.0, 1e-4);
  EXPECT_DOUBLE_EQ(w.near_walls, 0.5);  // within 2 diameters (20): robot 0 only
  // Within 4 diameters (40): robot 0's plant at (60, 75) is 25 away,
  // robot 1's at (30, 38) 18 away.
  EXPECT_DOUBLE_EQ(w.near_plants, 1.0);
  // Robot 0 faces +x and smells the plant behind it (cos = -1); robot 1 faces
  // +y and smells the plant straight ahead (cos = 1).
  EXPECT_EQ(w.smelling_frames, 2u);
  EXPECT_NEAR(w.smell_alignment, 0.0, 1e-6);
}

TEST(BehaviourTest, AWindowOfSomeTicksStartsTheNextWhereItEnds) {
  BehaviourMeter m(100, 200);
  for (uint64_t k = 0; k <= 5; ++k) m.add(frame(100 * k, 10 * k));  // ticks 0 .. 500
  const auto ws = m.windows();
  ASSERT_EQ(ws.size(), 2u);  // [0, 200] and [300, 500]: at most 200 ticks each
  EXPECT_EQ(ws[0].frames, 3u);
  EXPECT_EQ(ws[1].first_tick, 300u);
  // Its counters count from tick 200 (the window before's last frame): 300
  // ticks, 30 collisions of robot 0, none of robot 1.
  EXPECT_EQ(ws[1].counted_ticks, 300u);
  EXPECT_DOUBLE_EQ(ws[1].collisions_per_robot_tick, 30.0 / 600);
  EXPECT_EQ(ws[0].counted_ticks, 200u);
}

TEST(BehaviourTest, AGapOrANewSeasonStartsAWindow) {
  BehaviourMeter m(100);
  m.add(frame(0, 0));
  m.add(frame(100, 1));
  m.add(frame(5000, 2));  // a gap: another span
  ArenaView s3 = frame(5100, 3);
  s3.season = 3;
  m.add(s3);
  const auto ws = m.windows();
  ASSERT_EQ(ws.size(), 3u);
  EXPECT_EQ(ws[0].last_tick, 100u);
  EXPECT_EQ(ws[1].first_tick, 5000u);
  EXPECT_EQ(ws[1].frames, 1u);
  EXPECT_EQ(ws[1].collisions_per_robot_tick, 0);  // one frame: no ticks to count over
  EXPECT_EQ(ws[2].season, 3);
  std::ostringstream table;
  print_behaviour(ws, table);
  EXPECT_NE(table.str().find("5100-5100"), std::string::npos) << table.str();
}

}  // namespace
}  // namespace swarm::view
