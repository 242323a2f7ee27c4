// RobotNode: a frame of a tick the world cannot have sent (before the last
// one answered, or at or past the run's end) is dropped and counted, never
// stepped: one forged frame cannot stop the robot or move its time.
#include "robot_node/robot_node.h"

#include <gtest/gtest.h>

#include <vector>

#include "common/bus.h"
#include "test_util.h"

namespace swarm::robot {
namespace {

struct Motors : MotorHandler {
  std::vector<MotorCommand> got;
  void on_motor(const MotorCommand& m) override { got.push_back(m); }
};

TEST(RobotNodeTest, FramesFromBeyondTheRunOrFromThePastAreDroppedAndCounted) {
  RobotDef def;
  def.evolution.self_adaptive_tau = false;
  def.evolution.tau_min = 20;
  def.evolution.fixed_tau = 20;
  Robot robot(0, def, 7, nullptr, {});
  InMemoryBus bus;
  Motors motors;
  bus.add(&motors);
  RobotNode node(&robot, &bus);
  node.set_run_ticks(1000);
  testing::ToyTask task(42);
  const auto frame = [&](uint64_t tick) {
    Frame f;
    f.tick = tick;
    f.sensors = {task.sense()};
    f.plants_eaten = {0};
    node.on_frame(f);
  };
  for (uint64_t t = 0; t < 5; ++t) frame(t);
  ASSERT_EQ(motors.got.size(), 5u);
  frame(18446744073709551000ull);  // near 2^64
  frame(1000);                     // the run has ticks 0..999
  frame(2);                        // before the last answered
  EXPECT_EQ(motors.got.size(), 5u);
  EXPECT_EQ(node.frames_beyond_run(), 2u);
  EXPECT_EQ(node.frames_stale(), 1u);
  EXPECT_EQ(node.last_tick(), 4u);
  frame(4);  // a republished frame: answered again, not stepped
  frame(5);
  ASSERT_EQ(motors.got.size(), 7u);
  EXPECT_EQ(motors.got.back().tick, 5u);
  EXPECT_EQ(node.frames_repeated(), 1u);
  EXPECT_EQ(node.last_tick(), 5u);
}

TEST(RobotNodeTest, AFrameFurtherAheadThanTheWorldCanStepIsDroppedAndCounted) {
  RobotDef def;
  def.evolution.self_adaptive_tau = false;
  def.evolution.tau_min = 20;
  def.evolution.fixed_tau = 20;
  Robot robot(0, def, 7, nullptr, {});
  InMemoryBus bus;
  Motors motors;
  bus.add(&motors);
  RobotNode node(&robot, &bus);
  node.set_run_ticks(15'000'000);
  double now = 0;
  node.bound_ticks([&now] { return now; });
  testing::ToyTask task(42);
  const auto frame = [&](uint64_t tick) {
    Frame f;
    f.tick = tick;
    f.sensors = {task.sense()};
    f.plants_eaten = {0};
    node.on_frame(f);
  };
  for (uint64_t t = 0; t < 5; ++t) frame(t);
  now = 0.01;            // 10 ms: at most 100 + 1,000 ticks further
  frame(1'000'000);      // a million ticks ahead, within the run
  frame(5);
  EXPECT_EQ(node.frames_ahead(), 1u);
  EXPECT_EQ(node.last_tick(), 5u);  // its time did not move: the real frames go on
  EXPECT_FALSE(node.plausible_tick(14'999'999));  // a forged final status
  EXPECT_TRUE(node.plausible_tick(6));
  now = 20.0;  // a world silent for 20 s may have stepped 2M ticks
  frame(1'000'000);
  EXPECT_EQ(node.last_tick(), 1'000'000u);
  EXPECT_EQ(motors.got.size(), 7u);
}

}  // namespace
}  // namespace swarm::robot
