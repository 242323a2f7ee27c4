// EvaluationReport <-> swarm_dds_EvaluationReport (dds/wire_report.h): every
// field both ways, and each reason a received report is refused, on
// samples built by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "dds/wire_report.h"
#include "tests/dds/wire_test_util.h"
#include "tests/filled_messages.h"

namespace swarm::dds {
namespace {

using swarm::test::expect_same;
using swarm::test::filled_report;
using swarm::test::kRobots;
using testing::point_at;
using testing::values_of;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

SWARM_EXPECT_FIELDS(swarm_dds_EvaluationReport, 17);

class WireReportTest : public ::testing::Test {
 protected:
  // The filled report as a robot writes it, built apart from to_wire.
  WireReportTest() : want_(filled_report()), peers_(want_.cache_peers) {
    w_.robot_id = want_.robot_id;
    w_.tick = want_.tick;
    w_.tau = want_.tau;
    w_.fitness = want_.fitness;
    w_.plants = want_.plants;
    w_.is_child = want_.is_child;
    w_.genome_id = want_.genome_id;
    w_.parent_a = want_.parent_a;
    w_.parent_b = want_.parent_b;
    w_.genome_fitness = want_.genome_fitness;
    w_.genome_evaluations = want_.genome_evaluations;
    w_.cache_fill = want_.cache_fill;
    w_.gossip_sent = want_.gossip_sent;
    w_.gossip_received = want_.gossip_received;
    w_.gossip_rejected = want_.gossip_rejected;
    w_.cache_age_mean = want_.cache_age_mean;
  }
  std::string decode() {
    point_at(w_.cache_peers, peers_);
    return from_wire(w_, kRobots, &got_);
  }

  EvaluationReport want_;
  std::vector<uint32_t> peers_;
  swarm_dds_EvaluationReport w_{};
  EvaluationReport got_;
};

TEST_F(WireReportTest, EncodingFillsEveryWireField) {
  swarm_dds_EvaluationReport out{};
  to_wire(want_, &out);
  EXPECT_EQ(out.robot_id, w_.robot_id);
  EXPECT_EQ(out.tick, w_.tick);
  EXPECT_EQ(out.tau, w_.tau);
  EXPECT_EQ(out.fitness, w_.fitness);
  EXPECT_EQ(out.plants, w_.plants);
  EXPECT_EQ(out.is_child, w_.is_child);
  EXPECT_EQ(out.genome_id, w_.genome_id);
  EXPECT_EQ(out.parent_a, w_.parent_a);
  EXPECT_EQ(out.parent_b, w_.parent_b);
  EXPECT_EQ(out.genome_fitness, w_.genome_fitness);
  EXPECT_EQ(out.genome_evaluations, w_.genome_evaluations);
  EXPECT_EQ(out.cache_fill, w_.cache_fill);
  EXPECT_EQ(out.gossip_sent, w_.gossip_sent);
  EXPECT_EQ(out.gossip_received, w_.gossip_received);
  EXPECT_EQ(out.gossip_rejected, w_.gossip_rejected);
  EXPECT_EQ(values_of(out.cache_peers), peers_);
  EXPECT_EQ(out.cache_age_mean, w_.cache_age_mean);
}

TEST_F(WireReportTest, AnHonestReportIsAcceptedWithEveryField) {
  ASSERT_EQ(decode(), "");
  expect_same(got_, want_);
}

TEST_F(WireReportTest, EveryFieldSurvivesTheRoundTrip) {
  swarm_dds_EvaluationReport out{};
  to_wire(want_, &out);
  EvaluationReport back;
  ASSERT_EQ(from_wire(out, kRobots, &back), "");
  expect_same(back, want_);
}

TEST_F(WireReportTest, ARefusedReportLeavesTheDestinationAsItWas) {
  w_.tau = 0;
  got_.tick = 99;
  got_.cache_peers = {7};
  ASSERT_NE(decode(), "");
  EXPECT_EQ(got_.tick, 99u);
  EXPECT_EQ(got_.cache_peers, std::vector<uint32_t>{7});
}

TEST_F(WireReportTest, AReportFromAnUnknownRobotIsRefused) {
  w_.robot_id = kRobots;
  EXPECT_EQ(decode(), "report from unknown robot 5");
  w_.robot_id = kRobots - 1;
  EXPECT_EQ(decode(), "");
}

TEST_F(WireReportTest, AReportWithANonFiniteOrNegativeFitnessIsRefused) {
  for (double bad : {kNaN, kInf, -kInf, -0.5}) {
    w_.fitness = bad;
    EXPECT_EQ(decode(), "report fitness is not a finite non-negative number") << bad;
  }
  w_.fitness = 0.0;
  EXPECT_EQ(decode(), "");
}

TEST_F(WireReportTest, AReportWithANonFiniteGenomeFitnessIsRefused) {
  for (double bad : {kNaN, kInf, -kInf}) {
    w_.genome_fitness = bad;
    EXPECT_EQ(decode(), "report fitness is not a finite non-negative number") << bad;
  }
}

TEST_F(WireReportTest, AReportWithTauZeroIsRefused) {
  w_.tau = 0;
  EXPECT_EQ(decode(), "report with tau 0");
}

TEST_F(WireReportTest, AReportWithMoreCachePeersThanRobotsIsRefused) {
  peers_ = {0, 1, 2, 3, 4, 0};  // every id known, one too many
  EXPECT_EQ(decode(), "report with more cache peers than robots");
  peers_.pop_back();
  EXPECT_EQ(decode(), "");
}

TEST_F(WireReportTest, AReportNamingAnUnknownCachePeerIsRefused) {
  peers_ = {0, kRobots};
  EXPECT_EQ(decode(), "report names an unknown cache peer");
}

TEST_F(WireReportTest, AReportWithANonFiniteOrNegativeCacheAgeIsRefused) {
  for (double bad : {kNaN, kInf, -1.0}) {
    w_.cache_age_mean = bad;
    EXPECT_EQ(decode(), "report cache age is not a finite non-negative number") << bad;
  }
  w_.cache_age_mean = 0.0;
  EXPECT_EQ(decode(), "");
}

}  // namespace
}  // namespace swarm::dds
