// Each robot's recent path: bounded by its window, restarted by a jump back.
#include "view/trails.h"

#include <gtest/gtest.h>

#include "tests/view/small_arena.h"

namespace swarm::view {
namespace {

ArenaView at(uint64_t tick, float x) {
  ArenaView v = test::small_arena();
  v.tick = tick;
  v.bodies[0].x = x;
  return v;
}

TEST(TrailsTest, KeepsTheLastWindowOfTicksOldestFirst) {
  Trails t(300);
  for (uint64_t k = 0; k <= 10; ++k) t.add(at(100 * k, float(k)));
  ASSERT_EQ(t.robots(), 2u);
  const auto& p = t.of(0);
  ASSERT_EQ(p.size(), 4u);  // ticks 700, 800, 900, 1000
  EXPECT_EQ(p.front().tick, 700u);
  EXPECT_EQ(p.back().tick, 1000u);
  EXPECT_FLOAT_EQ(p.back().x, 10);
}

TEST(TrailsTest, AViewSeenTwiceAddsOnePoint) {
  Trails t(1000);
  t.add(at(100, 1));
  t.add(at(100, 1));
  EXPECT_EQ(t.of(0).size(), 1u);
}

TEST(TrailsTest, GoingBackInTimeOrAnotherSwarmStartsAfresh) {
  Trails t(1000);
  for (uint64_t k = 1; k <= 5; ++k) t.add(at(100 * k, float(k)));
  t.add(at(200, 9));  // a replay scrubbed back
  ASSERT_EQ(t.of(0).size(), 1u);
  EXPECT_FLOAT_EQ(t.of(0).front().x, 9);
  ArenaView three = at(300, 1);
  three.bodies.push_back(three.bodies[0]);
  t.add(three);
  EXPECT_EQ(t.robots(), 3u);
  EXPECT_EQ(t.of(2).size(), 1u);
}

}  // namespace
}  // namespace swarm::view
