// RobotStats <-> swarm_dds_RobotStats (dds/wire_stats.h), with its links
// and fault counts: every field both ways, and each reason received stats
// are refused, on samples built by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "dds/wire_stats.h"
#include "tests/dds/wire_test_util.h"
#include "tests/filled_messages.h"

namespace swarm::dds {
namespace {

using swarm::test::expect_same;
using swarm::test::filled_stats;
using swarm::test::kRobots;
using testing::point_at;

SWARM_EXPECT_FIELDS(swarm_dds_RobotStats, 9);
SWARM_EXPECT_FIELDS(swarm_dds_Link, 9);
SWARM_EXPECT_FIELDS(swarm_dds_Count, 2);
SWARM_EXPECT_FIELDS(swarm_dds_FaultCounts, 8);
SWARM_EXPECT_FIELDS(swarm_dds_Mind, 7);

swarm_dds_Link wire_link(const LinkCount& c) {
  swarm_dds_Link w{};
  w.peer = c.peer;
  w.sent = c.sent;
  w.received = c.received;
  w.lost = c.lost;
  w.duplicated = c.duplicated;
  w.reordered = c.reordered;
  w.latency_n = c.latency_n;
  w.latency_sum_us = c.latency_sum_us;
  w.latency_max_us = c.latency_max_us;
  return w;
}

void expect_same_link(const swarm_dds_Link& got, const swarm_dds_Link& want) {
  EXPECT_EQ(got.peer, want.peer);
  EXPECT_EQ(got.sent, want.sent);
  EXPECT_EQ(got.received, want.received);
  EXPECT_EQ(got.lost, want.lost);
  EXPECT_EQ(got.duplicated, want.duplicated);
  EXPECT_EQ(got.reordered, want.reordered);
  EXPECT_EQ(got.latency_n, want.latency_n);
  EXPECT_EQ(got.latency_sum_us, want.latency_sum_us);
  EXPECT_EQ(got.latency_max_us, want.latency_max_us);
}

class WireStatsTest : public ::testing::Test {
 protected:
  // The filled stats as a robot writes them, built apart from to_wire.
  WireStatsTest() : want_(filled_stats()) {
    for (const LinkCount& c : want_.links) links_.push_back(wire_link(c));
    names_.reserve(64 + 1);  // reasons added by the tests keep the names in place
    for (const auto& [name, n] : want_.rejected) add_reason(name, n);
    w_.robot_id = want_.robot_id;
    w_.tick = want_.tick;
    w_.evaluations = want_.evaluations;
    const MindInView& m = want_.mind;
    w_.mind.tau = m.tau;
    w_.mind.evaluation_ticks = m.evaluation_ticks;
    w_.mind.evaluation_plants = m.evaluation_plants;
    w_.mind.fitness = m.fitness;
    w_.mind.sigma = m.sigma;
    w_.mind.genome_id = m.genome_id;
    w_.mind.lineage = m.lineage;
    w_.cache_fill = want_.cache_fill;
    w_.radio_dropped = want_.radio_dropped;
    const FaultCounters& f = want_.faults;
    w_.faults.sent = f.sent;
    w_.faults.dropped_loss = f.dropped_loss;
    w_.faults.dropped_down = f.dropped_down;
    w_.faults.dropped_partition = f.dropped_partition;
    w_.faults.duplicated = f.duplicated;
    w_.faults.forwarded = f.forwarded;
    w_.faults.delivered = f.delivered;
    w_.faults.reordered = f.reordered;
  }
  void add_reason(const std::string& name, uint64_t n) {
    names_.push_back(name);
    rejected_.push_back(swarm_dds_Count{names_.back().data(), n});
  }
  std::string decode() {
    point_at(w_.links, links_);
    point_at(w_.rejected, rejected_);
    return from_wire(w_, kRobots, &got_);
  }

  RobotStats want_;
  std::vector<swarm_dds_Link> links_;
  std::vector<std::string> names_;
  std::vector<swarm_dds_Count> rejected_;
  swarm_dds_RobotStats w_{};
  RobotStats got_;
};

TEST_F(WireStatsTest, EncodingFillsEveryWireField) {
  WireRobotStats out;
  to_wire(want_, &out);
  EXPECT_EQ(out.msg.robot_id, w_.robot_id);
  EXPECT_EQ(out.msg.tick, w_.tick);
  EXPECT_EQ(out.msg.evaluations, w_.evaluations);
  EXPECT_EQ(out.msg.mind.tau, w_.mind.tau);
  EXPECT_EQ(out.msg.mind.evaluation_ticks, w_.mind.evaluation_ticks);
  EXPECT_EQ(out.msg.mind.evaluation_plants, w_.mind.evaluation_plants);
  EXPECT_EQ(out.msg.mind.fitness, w_.mind.fitness);
  EXPECT_EQ(out.msg.mind.sigma, w_.mind.sigma);
  EXPECT_EQ(out.msg.mind.genome_id, w_.mind.genome_id);
  EXPECT_EQ(out.msg.mind.lineage, w_.mind.lineage);
  EXPECT_EQ(out.msg.cache_fill, w_.cache_fill);
  EXPECT_EQ(out.msg.radio_dropped, w_.radio_dropped);
  ASSERT_EQ(out.msg.links._length, links_.size());
  for (size_t i = 0; i < links_.size(); ++i) {
    SCOPED_TRACE("link " + std::to_string(i));
    expect_same_link(out.msg.links._buffer[i], links_[i]);
  }
  ASSERT_EQ(out.msg.rejected._length, rejected_.size());
  for (size_t i = 0; i < rejected_.size(); ++i) {
    EXPECT_STREQ(out.msg.rejected._buffer[i].name, rejected_[i].name);
    EXPECT_EQ(out.msg.rejected._buffer[i].n, rejected_[i].n);
  }
  EXPECT_EQ(out.msg.faults.sent, w_.faults.sent);
  EXPECT_EQ(out.msg.faults.dropped_loss, w_.faults.dropped_loss);
  EXPECT_EQ(out.msg.faults.dropped_down, w_.faults.dropped_down);
  EXPECT_EQ(out.msg.faults.dropped_partition, w_.faults.dropped_partition);
  EXPECT_EQ(out.msg.faults.duplicated, w_.faults.duplicated);
  EXPECT_EQ(out.msg.faults.forwarded, w_.faults.forwarded);
  EXPECT_EQ(out.msg.faults.delivered, w_.faults.delivered);
  EXPECT_EQ(out.msg.faults.reordered, w_.faults.reordered);
}

TEST_F(WireStatsTest, HonestStatsAreAcceptedWithEveryField) {
  ASSERT_EQ(decode(), "");
  expect_same(got_, want_);
}

TEST_F(WireStatsTest, EveryFieldSurvivesTheRoundTrip) {
  WireRobotStats out;
  to_wire(want_, &out);
  RobotStats back;
  ASSERT_EQ(from_wire(out.msg, kRobots, &back), "");
  expect_same(back, want_);
}

TEST_F(WireStatsTest, AReasonsNameIsCutToSixtyFourCharactersAndAMissingOneIsEmpty) {
  add_reason(std::string(100, 'x'), 1);
  rejected_.push_back(swarm_dds_Count{nullptr, 2});
  ASSERT_EQ(decode(), "");
  ASSERT_EQ(got_.rejected.size(), 4u);
  EXPECT_EQ(got_.rejected[2].first, std::string(64, 'x'));
  EXPECT_EQ(got_.rejected[3].first, "");
  EXPECT_EQ(got_.rejected[3].second, 2u);
}

TEST_F(WireStatsTest, StatsFromAnUnknownRobotAreRefused) {
  w_.robot_id = kRobots;
  EXPECT_EQ(decode(), "robot stats from robot 5");
}

TEST_F(WireStatsTest, StatsWithMoreLinksThanRobotsAreRefused) {
  while (links_.size() < kRobots) links_.push_back(links_.front());
  EXPECT_EQ(decode(), "");
  links_.push_back(links_.front());
  EXPECT_EQ(decode(), "robot stats with more links than robots");
}

TEST_F(WireStatsTest, StatsWithMoreThanSixtyFourRejectReasonsAreRefused) {
  while (rejected_.size() < 64) add_reason("reason " + std::to_string(rejected_.size()), 1);
  EXPECT_EQ(decode(), "");
  add_reason("one too many", 1);
  EXPECT_EQ(decode(), "robot stats with too many reject reasons");
}

TEST_F(WireStatsTest, StatsWithALinkToAnUnknownRobotAreRefused) {
  links_.back().peer = kRobots;
  EXPECT_EQ(decode(), "robot stats with a link to robot 5");
}

TEST_F(WireStatsTest, StatsWithANonFiniteLatencyAreRefused) {
  links_.back().latency_sum_us = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(decode(), "robot stats with a non-finite latency");
  links_.back().latency_sum_us = 1.0;
  links_.back().latency_max_us = std::numeric_limits<double>::infinity();
  EXPECT_EQ(decode(), "robot stats with a non-finite latency");
}

TEST_F(WireStatsTest, StatsWithANonFiniteFitnessOrABadSigmaAreRefused) {
  w_.mind.fitness = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(decode(), "robot stats with a non-finite fitness or sigma");
  w_.mind.fitness = 1.0;
  w_.mind.sigma = -0.5;
  EXPECT_EQ(decode(), "robot stats with a non-finite fitness or sigma");
  w_.mind.sigma = 0.0;
  EXPECT_EQ(decode(), "");
}

}  // namespace
}  // namespace swarm::dds
