#include "core/tick_watch.h"

#include <gtest/gtest.h>

namespace swarm {
namespace {

WorldStatus status(uint64_t tick, uint64_t latency_us, uint32_t slowest, uint64_t deadlines,
                   uint32_t present = 3) {
  WorldStatus s;
  s.tick = tick;
  s.robots = 3;
  s.robots_present = present;
  s.tick_latency_us = latency_us;
  s.slowest_robot = slowest;
  s.deadlines_missed = deadlines;
  return s;
}

TEST(TickWatchTest, QuantilesAreBucketBoundsAndTheSlowestComeFirst) {
  TickWatch w;
  for (uint64_t t = 0; t < 90; ++t) w.on_status(status(t, 100, t % 2 ? 2 : 1, 4));
  for (uint64_t t = 90; t < 99; ++t) w.on_status(status(t, 1000, 2, 4));
  w.on_status(status(99, 200'000, WorldStatus::kNoRobot, 5, 2));  // a deadline
  const auto s = w.summary(5);
  EXPECT_EQ(s.ticks, 100u);
  EXPECT_EQ(s.deadlines_missed, 1u);  // 4 were missed before the watch began
  EXPECT_EQ(s.p50_us, 127u);          // 100 lies in [64, 128)
  EXPECT_EQ(s.p90_us, 127u);
  EXPECT_EQ(s.p99_us, 1023u);
  EXPECT_EQ(s.max_us, 200'000u);
  EXPECT_DOUBLE_EQ(s.mean_us, (90 * 100.0 + 9 * 1000.0 + 200'000.0) / 100);
  ASSERT_EQ(s.slowest.size(), 2u);
  EXPECT_EQ(s.slowest[0], (std::pair<uint32_t, uint64_t>{2, 54}));
  EXPECT_EQ(s.slowest[1], (std::pair<uint32_t, uint64_t>{1, 45}));
  EXPECT_EQ(s.histogram[6], 90u);
  EXPECT_EQ(s.present_min, 2u);
  EXPECT_EQ(s.present_max, 3u);
  EXPECT_EQ(s.present_last, 2u);
}

TEST(TickWatchTest, ADeadlineOnTheFirstTickSeenCounts) {
  TickWatch w;
  w.on_status(status(0, 200'000, WorldStatus::kNoRobot, 1));
  w.on_status(status(1, 50, 0, 1));
  EXPECT_EQ(w.summary().deadlines_missed, 1u);
  w.reset();
  EXPECT_EQ(w.summary().ticks, 0u);
  EXPECT_EQ(w.summary().p99_us, 0u);
}

TEST(TickWatchTest, TheFinalStatusIsNotATick) {
  TickWatch w;
  w.on_status(status(7, 10, 0, 0));
  WorldStatus last = status(7, 10, 0, 0);
  last.finished = true;
  w.on_status(last);
  EXPECT_EQ(w.summary().ticks, 1u);
}

// The world sends windows; a watch fed windows sums up as one fed statuses.
TEST(TickWatchTest, WindowsAddUpToTheStatusesTheyHold) {
  TickWatch whole, first, second, merged;
  for (uint64_t t = 0; t < 40; ++t) {
    const WorldStatus s = status(t, 50 + 10 * t, t % 3, t / 20, t == 30 ? 2 : 3);
    whole.on_status(s);
    (t < 25 ? first : second).on_status(s);
  }
  merged.add(first.window());
  merged.add(second.window());
  const auto a = whole.summary(3), b = merged.summary(3);
  EXPECT_EQ(a.ticks, b.ticks);
  EXPECT_EQ(a.histogram, b.histogram);
  EXPECT_EQ(a.slowest, b.slowest);
  EXPECT_EQ(a.p90_us, b.p90_us);
  EXPECT_DOUBLE_EQ(a.mean_us, b.mean_us);
  EXPECT_EQ(a.deadlines_missed, b.deadlines_missed);
  EXPECT_EQ(b.deadlines_missed, 1u);
  EXPECT_EQ(b.present_min, 2u);
  EXPECT_EQ(b.present_last, 3u);
  EXPECT_EQ(merged.window().tick, 39u);
}

// Issue 33: forged windows made swarm_inspect ticks report 4.6e18 ticks.
// A window of more ticks than its last tick is refused; sums saturate.
TEST(TickWatchTest, AWindowOfMoreTicksThanItsLastIsRefusedAndSumsSaturate) {
  TickWatch w;
  LockstepWindow forged;
  forged.tick = 520;
  forged.ticks = 4'600'000'000'000'000'000ull;
  w.add(forged);
  EXPECT_EQ(w.window().ticks, 0u);
  LockstepWindow big;
  big.tick = UINT64_MAX;
  big.ticks = UINT64_MAX - 1;
  big.sum_us = UINT64_MAX - 1;
  big.deadlines_missed = UINT64_MAX - 1;
  w.add(big);
  w.add(big);
  EXPECT_EQ(w.window().ticks, UINT64_MAX);
  EXPECT_EQ(w.window().sum_us, UINT64_MAX);
  EXPECT_EQ(w.window().deadlines_missed, UINT64_MAX);
}

TEST(SaturatingTest, FaultCountsFromOtherProcessesNeverWrap) {
  FaultCounters a, b;
  a.sent = (1ull << 63) - 1;
  b.sent = (1ull << 63) - 1;
  a.delivered = 3;
  b.delivered = 4;
  FaultCounters t;
  for (int i = 0; i < 4; ++i) t += (i % 2 ? a : b);
  EXPECT_EQ(t.sent, UINT64_MAX);
  EXPECT_EQ(t.delivered, 14u);
  EXPECT_EQ(saturating_add(UINT64_MAX, 0), UINT64_MAX);
  EXPECT_EQ(saturating_add(2, 3), 5u);
}

}  // namespace
}  // namespace swarm
