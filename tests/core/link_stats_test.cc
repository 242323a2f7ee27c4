#include "core/link_stats.h"

#include <gtest/gtest.h>

namespace swarm {
namespace {

constexpr int64_t kMs = 1'000'000;

LinkCount of(const LinkStats& s, uint32_t peer) {
  for (const LinkCount& c : s.snapshot()) {
    if (c.peer == peer) return c;
  }
  ADD_FAILURE() << "no link with " << peer;
  return {};
}

TEST(LinkStatsTest, SendersNumberEachDestinationFromOne) {
  LinkStats s;
  EXPECT_EQ(s.next_seq(4), 1u);
  EXPECT_EQ(s.next_seq(4), 2u);
  EXPECT_EQ(s.next_seq(9), 1u);
  EXPECT_EQ(of(s, 4).sent, 2u);
  EXPECT_EQ(of(s, 9).sent, 1u);
}

TEST(LinkStatsTest, GapsAreLostUntilTheyArriveLate) {
  LinkStats s;
  for (uint64_t q : {1, 2, 5}) s.on_received(3, 77, q, 0, 2 * kMs);
  LinkCount c = of(s, 3);
  EXPECT_EQ(c.received, 3u);
  EXPECT_EQ(c.lost, 2u);  // 3 and 4
  EXPECT_EQ(c.reordered, 0u);
  s.on_received(3, 77, 4, 0, 3 * kMs);  // late: no longer lost
  c = of(s, 3);
  EXPECT_EQ(c.received, 4u);
  EXPECT_EQ(c.lost, 1u);
  EXPECT_EQ(c.reordered, 1u);
  EXPECT_EQ(c.latency_n, 4u);
  EXPECT_DOUBLE_EQ(c.latency_max_us, 3000.0);
  EXPECT_DOUBLE_EQ(c.latency_mean_us(), (2000.0 * 3 + 3000.0) / 4);
}

TEST(LinkStatsTest, ASecondCopyIsADuplicateNotAReceipt) {
  LinkStats s;
  s.on_received(1, 5, 1, 0, kMs);
  s.on_received(1, 5, 2, 0, kMs);
  s.on_received(1, 5, 2, 0, kMs);
  s.on_received(1, 5, 1, 0, kMs);
  const LinkCount c = of(s, 1);
  EXPECT_EQ(c.received, 2u);
  EXPECT_EQ(c.duplicated, 2u);
  EXPECT_EQ(c.lost, 0u);
}

TEST(LinkStatsTest, ARestartedSenderNumbersAfreshAndItsLossesStay) {
  LinkStats s;
  s.on_received(2, 10, 1, 0, kMs);
  s.on_received(2, 10, 4, 0, kMs);  // 2, 3 lost
  s.on_received(2, 11, 1, 0, kMs);  // new incarnation: not a duplicate
  s.on_received(2, 11, 2, 0, kMs);
  const LinkCount c = of(s, 2);
  EXPECT_EQ(c.received, 4u);
  EXPECT_EQ(c.duplicated, 0u);
  EXPECT_EQ(c.lost, 2u);
}

TEST(LinkStatsTest, FarBeyondTheWindowStillCountsTheGap) {
  LinkStats s;
  s.on_received(6, 1, 1, 0, kMs);
  s.on_received(6, 1, 1 + 3 * LinkStats::kWindow, 0, kMs);
  s.on_received(6, 1, 2, 0, kMs);  // too old to tell: counted as a duplicate
  const LinkCount c = of(s, 6);
  EXPECT_EQ(c.received, 2u);
  EXPECT_EQ(c.lost, 3 * LinkStats::kWindow - 1);
  EXPECT_EQ(c.duplicated, 1u);
}

// Issue 33: one sample with the sender's incarnation and seq = last +
// 10^12 made the link "100% lost" for the rest of the run. A jump past
// kMaxJump starts a new run of numbers, its gap not lost; the real sender's
// next number, as far back, starts another.
TEST(LinkStatsTest, AJumpFarBeyondAnyLossNumbersAnewAndIsNoLoss) {
  LinkStats s;
  for (uint64_t q = 1; q <= 10; ++q) {
    if (q != 5) s.on_received(4, 7, q, 0, kMs);  // 5 lost
  }
  s.on_received(4, 7, 10 + 1'000'000'000'000ull, 0, kMs);  // forged
  for (uint64_t q = 11; q <= 20; ++q) s.on_received(4, 7, q, 0, kMs);
  LinkCount c = of(s, 4);
  EXPECT_EQ(c.received, 20u);
  EXPECT_EQ(c.lost, 1u);
  EXPECT_EQ(c.duplicated, 0u);
  s.on_received(4, 7, 18, 0, kMs);  // a copy from before the latest run: old, not counted twice
  s.on_received(4, 7, UINT64_MAX, 0, kMs);
  s.on_received(4, 7, 21, 0, kMs);
  c = of(s, 4);
  EXPECT_EQ(c.lost, 1u);
  EXPECT_EQ(c.received, 22u);
}

TEST(LinkStatsTest, ImplausibleLatenciesAreNotCounted) {
  LinkStats s;
  s.on_received(8, 1, 1, 5 * kMs, kMs);                             // from the future
  s.on_received(8, 1, 2, 0, LinkStats::kMaxLatencyNs + kMs);         // a minute late
  s.on_received(8, 1, 0, 0, kMs);                                   // unnumbered
  const LinkCount c = of(s, 8);
  EXPECT_EQ(c.received, 2u);
  EXPECT_EQ(c.latency_n, 0u);
  EXPECT_EQ(c.duplicated, 1u);
}

}  // namespace
}  // namespace swarm
