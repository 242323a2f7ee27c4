// WorldStatus <-> swarm_dds_WorldStatus (dds/wire_status.h): every field
// both ways, and the one reason a received status is refused.
#include <gtest/gtest.h>

#include "dds/wire_status.h"
#include "tests/filled_messages.h"

namespace swarm::dds {
namespace {

using swarm::test::expect_same;
using swarm::test::filled_status;

SWARM_EXPECT_FIELDS(swarm_dds_WorldStatus, 11);

class WireStatusTest : public ::testing::Test {
 protected:
  // The filled status as the world writes it, built apart from to_wire.
  WireStatusTest() : want_(filled_status()) {
    w_.tick = want_.tick;
    w_.season = want_.season;
    w_.robots = want_.robots;
    w_.robots_present = want_.robots_present;
    w_.plants_eaten_total = want_.plants_eaten_total;
    w_.collisions_total = want_.collisions_total;
    w_.reports_total = want_.reports_total;
    w_.finished = want_.finished;
    w_.tick_latency_us = want_.tick_latency_us;
    w_.slowest_robot = want_.slowest_robot;
    w_.deadlines_missed = want_.deadlines_missed;
  }
  WorldStatus want_;
  swarm_dds_WorldStatus w_{};
};

TEST_F(WireStatusTest, EncodingFillsEveryWireField) {
  swarm_dds_WorldStatus out{};
  to_wire(want_, &out);
  EXPECT_EQ(out.tick, w_.tick);
  EXPECT_EQ(out.season, w_.season);
  EXPECT_EQ(out.robots, w_.robots);
  EXPECT_EQ(out.robots_present, w_.robots_present);
  EXPECT_EQ(out.plants_eaten_total, w_.plants_eaten_total);
  EXPECT_EQ(out.collisions_total, w_.collisions_total);
  EXPECT_EQ(out.reports_total, w_.reports_total);
  EXPECT_EQ(out.finished, w_.finished);
  EXPECT_EQ(out.tick_latency_us, w_.tick_latency_us);
  EXPECT_EQ(out.slowest_robot, w_.slowest_robot);
  EXPECT_EQ(out.deadlines_missed, w_.deadlines_missed);
}

TEST_F(WireStatusTest, AnHonestStatusIsAcceptedWithEveryField) {
  WorldStatus got;
  ASSERT_EQ(from_wire(w_, &got), "");
  expect_same(got, want_);
}

TEST_F(WireStatusTest, EveryFieldSurvivesTheRoundTrip) {
  swarm_dds_WorldStatus out{};
  to_wire(want_, &out);
  WorldStatus back;
  ASSERT_EQ(from_wire(out, &back), "");
  expect_same(back, want_);
}

TEST_F(WireStatusTest, AStatusWithMoreRobotsPresentThanRobotsIsRefused) {
  WorldStatus got;
  w_.robots_present = w_.robots + 1;
  EXPECT_EQ(from_wire(w_, &got), "status with more robots present than robots");
  w_.robots_present = w_.robots;
  EXPECT_EQ(from_wire(w_, &got), "");
}

}  // namespace
}  // namespace swarm::dds
