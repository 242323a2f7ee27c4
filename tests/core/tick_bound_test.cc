#include "core/tick_bound.h"

#include <gtest/gtest.h>

namespace swarm {
namespace {

TEST(TickBoundTest, ATickMayBeAheadByTheSlackPlusWhatTheSwarmCanStepSince) {
  TickBound b(1000, 10.0, 100, 1000.0);  // at tick 1000 at 10 s; 1,000 ticks/s at most
  EXPECT_EQ(b.limit(10.0), 1100u);
  EXPECT_TRUE(b.accept(1100, 10.0));
  EXPECT_FALSE(b.accept(1201, 10.0));  // our view moved to 1100
  EXPECT_TRUE(b.accept(1700, 10.5));   // 500 ticks in 0.5 s
  EXPECT_TRUE(b.accept(5, 10.5));      // the past is not the bound's business
  EXPECT_EQ(b.tick(), 1700u);
  EXPECT_FALSE(b.plausible(UINT64_MAX, 1e9));
  EXPECT_EQ(b.limit(9.0), 1800u);  // a clock before our anchor: no time passed
}

TEST(TickBoundTest, TheLimitSaturatesInsteadOfWrapping) {
  TickBound b(UINT64_MAX - 10, 0.0);
  EXPECT_EQ(b.limit(1.0), UINT64_MAX);
  EXPECT_TRUE(b.plausible(UINT64_MAX, 1.0));
}

}  // namespace
}  // namespace swarm
