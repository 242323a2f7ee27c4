// LockstepWindow <-> swarm_dds_LockstepWindow (dds/wire_lockstep.h): every
// field both ways, and each reason a received window is refused, on
// samples built by hand.
#include <gtest/gtest.h>

#include <vector>

#include "dds/wire_lockstep.h"
#include "tests/dds/wire_test_util.h"
#include "tests/filled_messages.h"

namespace swarm::dds {
namespace {

using swarm::test::expect_same;
using swarm::test::filled_lockstep;
using swarm::test::kRobots;
using testing::point_at;
using testing::values_of;

SWARM_EXPECT_FIELDS(swarm_dds_LockstepWindow, 12);

class WireLockstepTest : public ::testing::Test {
 protected:
  // The filled window as the world writes it, built apart from to_wire:
  // its (robot, ticks) pairs as two parallel sequences.
  WireLockstepTest() : want_(filled_lockstep()), histogram_(want_.histogram) {
    for (const auto& [robot, n] : want_.last) {
      last_robot_.push_back(robot);
      last_count_.push_back(n);
    }
    w_.tick = want_.tick;
    w_.ticks = want_.ticks;
    w_.sum_us = want_.sum_us;
    w_.max_us = want_.max_us;
    w_.deadlines_missed = want_.deadlines_missed;
    w_.robots = want_.robots;
    w_.present_min = want_.present_min;
    w_.present_max = want_.present_max;
    w_.present_last = want_.present_last;
  }
  std::string decode() {
    point_at(w_.histogram, histogram_);
    point_at(w_.last_robot, last_robot_);
    point_at(w_.last_count, last_count_);
    return from_wire(w_, kRobots, &got_);
  }

  LockstepWindow want_;
  std::vector<uint64_t> histogram_, last_count_;
  std::vector<uint32_t> last_robot_;
  swarm_dds_LockstepWindow w_{};
  LockstepWindow got_;
};

TEST_F(WireLockstepTest, EncodingFillsEveryWireField) {
  WireLockstep out;
  to_wire(want_, &out);
  EXPECT_EQ(out.msg.tick, w_.tick);
  EXPECT_EQ(out.msg.ticks, w_.ticks);
  EXPECT_EQ(out.msg.sum_us, w_.sum_us);
  EXPECT_EQ(out.msg.max_us, w_.max_us);
  EXPECT_EQ(values_of(out.msg.histogram), histogram_);
  EXPECT_EQ(values_of(out.msg.last_robot), last_robot_);
  EXPECT_EQ(values_of(out.msg.last_count), last_count_);
  EXPECT_EQ(out.msg.deadlines_missed, w_.deadlines_missed);
  EXPECT_EQ(out.msg.robots, w_.robots);
  EXPECT_EQ(out.msg.present_min, w_.present_min);
  EXPECT_EQ(out.msg.present_max, w_.present_max);
  EXPECT_EQ(out.msg.present_last, w_.present_last);
}

TEST_F(WireLockstepTest, AnHonestWindowIsAcceptedWithEveryField) {
  ASSERT_EQ(decode(), "");
  expect_same(got_, want_);
}

TEST_F(WireLockstepTest, EveryFieldSurvivesTheRoundTrip) {
  WireLockstep out;
  to_wire(want_, &out);
  LockstepWindow back;
  ASSERT_EQ(from_wire(out.msg, kRobots, &back), "");
  expect_same(back, want_);
}

TEST_F(WireLockstepTest, AWindowWithoutItsTwentyFourBucketsIsRefused) {
  histogram_.pop_back();
  EXPECT_EQ(decode(), "lockstep window with 23 buckets");
  histogram_.resize(LockstepWindow::kBuckets + 1);
  EXPECT_EQ(decode(), "lockstep window with 25 buckets");
}

TEST_F(WireLockstepTest, AWindowWhoseSlowestRobotListsDifferInLengthIsRefused) {
  last_count_.pop_back();
  EXPECT_EQ(decode(), "lockstep window with mismatched slowest-robot lists");
}

TEST_F(WireLockstepTest, AWindowNamingMoreSlowestRobotsThanRobotsIsRefused) {
  last_robot_ = {0, 1, 2, 3, 4, 0};
  last_count_.assign(last_robot_.size(), 1);
  EXPECT_EQ(decode(), "lockstep window with mismatched slowest-robot lists");
  last_robot_.pop_back();
  last_count_.pop_back();
  EXPECT_EQ(decode(), "");
}

TEST_F(WireLockstepTest, AWindowWhosePresenceIsNotMinUpToMaxUpToItsRobotsIsRefused) {
  w_.present_min = w_.present_max + 1;
  EXPECT_EQ(decode(), "lockstep window with more robots present than robots");
  w_.present_min = 0;
  w_.present_max = w_.robots + 1;
  EXPECT_EQ(decode(), "lockstep window with more robots present than robots");
  w_.present_min = w_.present_max = w_.robots;
  EXPECT_EQ(decode(), "");
}

TEST_F(WireLockstepTest, AWindowNamingAnUnknownRobotIsRefused) {
  last_robot_.back() = kRobots;
  EXPECT_EQ(decode(), "lockstep window naming robot 5");
}

}  // namespace
}  // namespace swarm::dds
