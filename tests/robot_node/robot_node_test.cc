// RobotNode: a frame of a tick the world cannot have sent (before the last
// one answered, or at or past the run's end) is dropped and counted, never
// stepped: one forged frame cannot stop the robot or move its time.
#include "robot_node/robot_node.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/bus.h"
#include "test_util.h"

namespace swarm::robot {
namespace {

struct Motors : MotorHandler {
  std::vector<MotorCommand> got;
  void on_motor(const MotorCommand& m) override { got.push_back(m); }
};

// One robot of fixed tau 20 behind a RobotNode on an in-memory bus; frame(t)
// hands it the frame of tick t, and motors.got holds what it answered.
class RobotNodeTest : public ::testing::Test {
 protected:
  static RobotDef def() {
    RobotDef d;
    d.evolution.self_adaptive_tau = false;
    d.evolution.tau_min = 20;
    d.evolution.fixed_tau = 20;
    return d;
  }

  RobotNodeTest() : robot(0, def(), 7, nullptr, {}), node(&robot, &bus) { bus.add(&motors); }

  void frame(uint64_t tick) {
    Frame f;
    f.tick = tick;
    f.sensors = {task.sense()};
    f.plants_eaten = {0};
    node.on_frame(f);
  }

  Robot robot;
  InMemoryBus bus;
  testing::ToyTask task{42};
  Motors motors;
  RobotNode node;
};

TEST_F(RobotNodeTest, FramesFromBeyondTheRunOrFromThePastAreDroppedAndCounted) {
  node.set_run_ticks(1000);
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

TEST_F(RobotNodeTest, AFrameFurtherAheadThanTheWorldCanStepIsDroppedAndCounted) {
  node.set_run_ticks(15'000'000);
  double now = 0;
  node.bound_ticks([&now] { return now; });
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

TEST_F(RobotNodeTest, OnlyAPlausibleFinalStatusEndsTheRunAndTheLastLineSaysSo) {
  node.set_run_ticks(15'000'000);
  double now = 0;
  node.bound_ticks([&now] { return now; });
  for (uint64_t t = 0; t < 5; ++t) frame(t);
  EXPECT_EQ(exit_status(node, false, 15'000'000), 130);  // stopped before the end
  const auto status = [&](uint64_t tick, bool finished) {
    WorldStatus s;
    s.tick = tick;
    s.finished = finished;
    node.on_status(s);
  };
  status(5'000'000, true);  // forged: far ahead
  status(5, false);         // not a final status
  EXPECT_FALSE(node.finished());
  EXPECT_EQ(node.final_statuses_ahead(), 1u);
  status(5, true);
  EXPECT_TRUE(node.finished());
  EXPECT_EQ(exit_status(node, false, 15'000'000), 0);
  EXPECT_EQ(exit_status(node, true, 15'000'000), 1);  // the world went silent
  EXPECT_EQ(final_line(node, 3, "malformed 0", 7, 0),
            "robot_node: robot 0: 3 evaluations published; dropped: frames 0 without our slot, 0 stale, 0 beyond "
            "the run, 0 ahead of time; final statuses 1 ahead of time; malformed 0; radio dropped 7; exit 0 (done)");
  EXPECT_EQ(final_line(node, 3, "malformed 0", std::nullopt, 130).find("radio"), std::string::npos);
}

TEST_F(RobotNodeTest, TheRunsLastFrameAnsweredEndsTheRunWithoutAFinalStatus) {
  node.set_run_ticks(5);
  EXPECT_EQ(exit_status(node, false, 5), 130);  // no frame yet
  for (uint64_t t = 0; t < 5; ++t) frame(t);
  EXPECT_FALSE(node.finished());
  EXPECT_EQ(exit_status(node, false, 5), 0);
}

}  // namespace
}  // namespace swarm::robot
