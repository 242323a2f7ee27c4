#include "inspect/spread_watch.h"

#include <gtest/gtest.h>

namespace swarm::inspect {
namespace {

TEST(SpreadWatchTest, ANewGenomeReachesHalfThenAllFromItsBirth) {
  SpreadWatch w;
  w.on_message(0, 1, 100, {7});  // 7 was born before the watch: not new
  w.on_birth(9, 0, 180);         // robot 0's child, in its population from 180
  w.on_message(0, 1, 200, {9});
  w.on_message(1, 2, 230, {9, 7});
  w.on_message(2, 3, 290, {9});  // 4 of 4 robots: all after 110 ticks
  const auto s = w.summary(4);
  EXPECT_EQ(s.watched, 4u);
  EXPECT_EQ(s.new_genomes, 1u);
  EXPECT_EQ(s.reached_half, 1u);
  EXPECT_EQ(s.reached_all, 1u);
  EXPECT_DOUBLE_EQ(s.half_median, 20.0);  // robots 0 (birth) and 1 (tick 200)
  EXPECT_DOUBLE_EQ(s.p90_median, 110.0);  // 90% of 4 is all 4
  EXPECT_DOUBLE_EQ(s.all_median, 110.0);
}

TEST(SpreadWatchTest, AGenomeThatNeverGetsEverywhereCountsOnlyForHalf) {
  SpreadWatch w;
  w.on_birth(5, 0, 10);
  w.on_message(0, 1, 10, {5});
  w.on_message(1, 2, 40, {5});
  w.on_birth(6, 3, 20);  // born but never gossiped (not in the population): not counted
  const auto s = w.summary(6);
  EXPECT_EQ(s.new_genomes, 1u);
  EXPECT_EQ(s.reached_half, 1u);
  EXPECT_EQ(s.reached_all, 0u);
  EXPECT_DOUBLE_EQ(s.half_median, 30.0);
  EXPECT_EQ(w.summary(0).reached_half, 0u);
}

TEST(SpreadWatchTest, OnlyTheWatchedRobotsCount) {
  SpreadWatch w(2);  // robots 0 and 1 watched of 10
  w.on_birth(3, 5, 100);
  w.on_message(5, 7, 110, {3});  // neither watched (and not read, in practice)
  w.on_message(5, 1, 150, {3});
  w.on_message(7, 0, 400, {3});
  const auto s = w.summary(10);
  EXPECT_EQ(s.watched, 2u);
  EXPECT_EQ(s.reached_all, 1u);
  EXPECT_DOUBLE_EQ(s.half_median, 50.0);  // the 1st of 2 watched
  EXPECT_DOUBLE_EQ(s.all_median, 300.0);  // the 2nd of 2
  EXPECT_EQ(SpreadWatch(20).summary(10).watched, 10u);
}

}  // namespace
}  // namespace swarm::inspect
