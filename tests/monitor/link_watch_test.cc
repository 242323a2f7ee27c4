#include "monitor/link_watch.h"

#include <gtest/gtest.h>

namespace swarm::monitor {
namespace {

LinkCount link(uint32_t peer, uint64_t sent, uint64_t received, uint64_t lost, uint64_t n = 0,
               double sum = 0.0) {
  LinkCount c;
  c.peer = peer;
  c.sent = sent;
  c.received = received;
  c.lost = lost;
  c.latency_n = n;
  c.latency_sum_us = sum;
  c.latency_max_us = n ? sum : 0.0;
  return c;
}

RobotStats stats(uint32_t id, std::vector<LinkCount> links) {
  RobotStats s;
  s.robot_id = id;
  s.links = std::move(links);
  return s;
}

const LinkRow* row(const std::vector<LinkRow>& rows, uint32_t from, uint32_t to) {
  for (const LinkRow& r : rows) {
    if (r.from == from && r.to == to) return &r;
  }
  return nullptr;
}

TEST(LinkWatchTest, SentComesFromTheSenderTheRestFromTheReceiverOverTheWatch) {
  LinkWatch w;
  // First sight: the baseline.
  w.on_stats(stats(0, {link(1, 10, 0, 0)}));
  w.on_stats(stats(1, {link(0, 0, 8, 2, 8, 800.0)}));
  // A second later.
  w.on_stats(stats(0, {link(1, 30, 0, 0)}));
  w.on_stats(stats(1, {link(0, 0, 22, 8, 22, 2200.0 + 800.0)}));
  const auto rows = w.rows();
  const LinkRow* r = row(rows, 0, 1);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->sent, 20u);
  EXPECT_EQ(r->received, 14u);
  EXPECT_EQ(r->lost, 6u);
  EXPECT_DOUBLE_EQ(r->latency_mean_us, 2200.0 / 14);
  EXPECT_DOUBLE_EQ(r->loss(), 6.0 / 20);
  EXPECT_DOUBLE_EQ(w.loss(), 6.0 / 20);
  EXPECT_EQ(row(rows, 1, 0), nullptr);  // nothing went that way
}

TEST(LinkWatchTest, ARestartedRobotCountsFromZeroAgain) {
  LinkWatch w;
  w.on_stats(stats(2, {link(3, 0, 100, 10)}));
  w.on_stats(stats(2, {link(3, 0, 5, 1)}));  // counters went back: a new process
  const auto rows = w.rows();  // held: row() points into it
  const LinkRow* r = row(rows, 3, 2);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->received, 5u);
  EXPECT_EQ(r->lost, 1u);
}

TEST(LinkWatchTest, NoStatsNoLoss) {
  LinkWatch w;
  EXPECT_TRUE(w.rows().empty());
  EXPECT_EQ(w.loss(), 0.0);
}

}  // namespace
}  // namespace swarm::monitor
