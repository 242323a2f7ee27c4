#include "inspect/spread_watch.h"

#include <gtest/gtest.h>

namespace swarm::inspect {
namespace {

TEST(SpreadWatchTest, ANewGenomeReachesHalfThenAll) {
  SpreadWatch w(1.0);
  w.on_message(0, 1, 100, {7}, 0.5);   // 7 was there before the watch warmed up
  w.on_message(0, 1, 200, {9}, 2.0);   // 9 is new: robots 0 and 1 at tick 200
  w.on_message(1, 2, 230, {9, 7}, 2.1);
  w.on_message(2, 3, 290, {9}, 2.2);   // 4 of 4 robots: all after 90 ticks
  const auto s = w.summary(4);
  EXPECT_EQ(s.new_genomes, 1u);
  EXPECT_EQ(s.reached_half, 1u);
  EXPECT_EQ(s.reached_all, 1u);
  EXPECT_DOUBLE_EQ(s.half_median, 0.0);  // two robots hold it with its first message
  EXPECT_DOUBLE_EQ(s.all_median, 90.0);
}

TEST(SpreadWatchTest, AGenomeThatNeverGetsEverywhereCountsOnlyForHalf) {
  SpreadWatch w(0.0);
  w.on_message(0, 1, 10, {5}, 0.0);
  w.on_message(1, 2, 40, {5}, 0.0);
  const auto s = w.summary(6);
  EXPECT_EQ(s.new_genomes, 1u);
  EXPECT_EQ(s.reached_half, 1u);
  EXPECT_EQ(s.reached_all, 0u);
  EXPECT_DOUBLE_EQ(s.half_median, 30.0);
  EXPECT_EQ(w.summary(0).reached_half, 0u);
}

}  // namespace
}  // namespace swarm::inspect
