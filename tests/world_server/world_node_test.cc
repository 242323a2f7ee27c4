// WorldNode's lockstep bookkeeping: who is present, which motors count, and
// how a robot that missed a deadline comes back.
#include "world_server/world_node.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/world_server/world_test_util.h"

namespace swarm::world {
namespace {

struct StatusLog : StatusHandler {
  std::vector<WorldStatus> got;
  void on_status(const WorldStatus& s) override { got.push_back(s); }
};

class WorldNodeTest : public ::testing::Test {
 protected:
  WorldNodeTest() : world_(testing::tiny_def(3)), node_(&world_, &bus_, /*all_present=*/false) {
    bus_.add(&log_);
  }
  MotorCommand motor(uint32_t id, uint64_t tick, bool reported = false) {
    return MotorCommand{id, tick, Motor{0.5f, 0.5f}, reported};
  }
  World world_;
  InMemoryBus bus_;
  StatusLog log_;
  WorldNode node_;
};

TEST_F(WorldNodeTest, RobotsBecomePresentByAnswering) {
  node_.publish_frame();
  EXPECT_EQ(node_.present_count(), 0u);
  EXPECT_TRUE(node_.all_answered());  // nobody to wait for
  node_.on_motor(motor(1, 0));
  EXPECT_EQ(node_.present_count(), 1u);
  EXPECT_TRUE(node_.all_answered());
  node_.finish_tick();
  EXPECT_EQ(world_.tick(), 1u);
  node_.publish_frame();
  EXPECT_FALSE(node_.all_answered());  // robot 1 is waited for now
}

TEST_F(WorldNodeTest, RejectsNonsenseAndCountsWhy) {
  for (uint32_t i = 0; i < 3; ++i) node_.set_present(i, true);
  node_.publish_frame();
  node_.on_motor(motor(7, 0));
  node_.on_motor(motor(0, 5));
  node_.on_motor(MotorCommand{0, 0, Motor{std::nanf(""), 0.0f}, false});
  node_.on_motor(motor(0, 0));
  node_.on_motor(motor(0, 0));
  EXPECT_EQ(node_.rejected(MotorReject::kUnknownRobot), 1u);
  EXPECT_EQ(node_.rejected(MotorReject::kWrongTick), 1u);
  EXPECT_EQ(node_.rejected(MotorReject::kNotFinite), 1u);
  EXPECT_EQ(node_.rejected(MotorReject::kDuplicate), 1u);
  EXPECT_EQ(node_.answered(), 1u);
}

TEST_F(WorldNodeTest, SilentRobotBecomesAbsentAndALateMotorBringsItBack) {
  for (uint32_t i = 0; i < 3; ++i) node_.set_present(i, true);
  node_.publish_frame();
  node_.on_motor(motor(0, 0));
  node_.on_motor(motor(1, 0));
  EXPECT_FALSE(node_.all_answered());
  node_.finish_tick();  // the deadline passed without robot 2
  EXPECT_FALSE(node_.present(2));
  EXPECT_EQ(node_.present_count(), 2u);

  node_.publish_frame();  // tick 1
  node_.on_motor(motor(2, 0, /*reported=*/true));  // robot 2's answer to tick 0, late
  EXPECT_TRUE(node_.present(2));
  EXPECT_EQ(node_.late(), 1u);
  EXPECT_EQ(node_.answered(), 0u);  // it does not answer tick 1
  EXPECT_FALSE(node_.all_answered());
  node_.on_motor(motor(0, 1));
  node_.on_motor(motor(1, 1));
  node_.on_motor(motor(2, 1));
  EXPECT_TRUE(node_.all_answered());
  node_.finish_tick();
  // The late motor's report is counted, so the monitor waits for it.
  ASSERT_EQ(log_.got.size(), 2u);
  EXPECT_EQ(log_.got[0].reports_total, 0u);
  EXPECT_EQ(log_.got[1].reports_total, 1u);
  EXPECT_EQ(log_.got[1].robots_present, 3u);
}

TEST_F(WorldNodeTest, AStaleMotorFromAPresentRobotIsRejected) {
  node_.set_present(0, true);
  node_.publish_frame();
  node_.on_motor(motor(0, 0));
  node_.finish_tick();
  node_.publish_frame();
  node_.on_motor(motor(0, 0));  // a repeat of the answer to a republished frame
  EXPECT_EQ(node_.rejected(MotorReject::kWrongTick), 1u);
  EXPECT_EQ(node_.late(), 0u);
}

}  // namespace
}  // namespace swarm::world
