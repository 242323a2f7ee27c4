// Lockstep: a tick advances on its last motor or at the deadline; a quiet
// wait republishes the frame; the run ends at the tick asked for.
#include "world_server/lockstep.h"

#include <gtest/gtest.h>

#include "tests/world_server/world_test_util.h"

namespace swarm::world {
namespace {

// Counts frames; robots answer only when the test says.
struct FrameLog : FrameHandler {
  std::vector<uint64_t> ticks;
  void on_frame(const Frame& f) override { ticks.push_back(f.tick); }
};

class LockstepTest : public ::testing::Test {
 protected:
  LockstepTest()
      : world_(testing::tiny_def(2)),
        node_(&world_, &bus_, /*all_present=*/true),
        step_(&node_, &bus_, Lockstep::Def{3, 200, 50}, [this] { return now_; }) {
    bus_.add(&frames_);
  }
  void answer(uint32_t id) { step_.on_motor(MotorCommand{id, world_.tick(), Motor{1.0f, 1.0f}, false}); }

  int64_t now_ = 1000;
  World world_;
  InMemoryBus bus_;
  FrameLog frames_;
  WorldNode node_;
  Lockstep step_;
};

TEST_F(LockstepTest, TheLastMotorAdvancesTheTick) {
  step_.start();
  ASSERT_EQ(frames_.ticks, (std::vector<uint64_t>{0}));
  answer(0);
  EXPECT_EQ(world_.tick(), 0u);
  answer(1);
  EXPECT_EQ(world_.tick(), 1u);
  EXPECT_EQ(frames_.ticks, (std::vector<uint64_t>{0, 1}));
  answer(0);
  answer(1);
  answer(0);
  answer(1);
  EXPECT_TRUE(step_.finished());
  EXPECT_EQ(world_.tick(), 3u);
  EXPECT_EQ(frames_.ticks.size(), 3u);  // no frame for tick 3: the run is over
  EXPECT_EQ(step_.deadlines_missed(), 0u);
}

TEST_F(LockstepTest, AQuietWaitRepublishesThenTheDeadlineMarksTheSilentAbsent) {
  step_.start();
  answer(0);
  now_ += 49;
  EXPECT_EQ(step_.on_timer(), 1);  // 1 ns to the republish time
  now_ += 1;
  EXPECT_EQ(step_.on_timer(), 50);  // republished; 50 ns to the next one
  EXPECT_EQ(step_.republished(), 1u);
  EXPECT_EQ(frames_.ticks, (std::vector<uint64_t>{0, 0}));
  uint32_t present_seen = 99;
  step_.on_presence = [&](uint32_t present, uint64_t) { present_seen = present; };
  now_ += 150;  // 200 since the frame went out
  step_.on_timer();
  EXPECT_EQ(step_.deadlines_missed(), 1u);
  EXPECT_EQ(world_.tick(), 1u);
  EXPECT_FALSE(node_.present(1));
  EXPECT_EQ(present_seen, 1u);
  answer(0);  // robot 1 is not waited for any more
  EXPECT_EQ(world_.tick(), 2u);
}

TEST_F(LockstepTest, WithNobodyPresentEachTimerCallStepsOneTick) {
  node_.set_present(0, false);
  node_.set_present(1, false);
  step_.start();
  EXPECT_EQ(step_.on_timer(), 0);
  EXPECT_EQ(world_.tick(), 1u);
  step_.on_timer();
  step_.on_timer();
  EXPECT_TRUE(step_.finished());
  EXPECT_EQ(world_.tick(), 3u);
}

// The status of each tick says how long the lockstep waited and for whom.
TEST(LockstepTimingTest, StatusesCarryTheWaitAndTheSlowestRobot) {
  struct Statuses : StatusHandler {
    std::vector<WorldStatus> got;
    void on_status(const WorldStatus& s) override { got.push_back(s); }
  } statuses;
  int64_t now = 0;
  World world(testing::tiny_def(2));
  InMemoryBus bus;
  bus.add(&statuses);
  WorldNode node(&world, &bus, /*all_present=*/true);
  Lockstep step(&node, &bus, Lockstep::Def{5, 200'000'000, 100'000'000}, [&] { return now; });
  auto answer = [&](uint32_t id) {
    step.on_motor(MotorCommand{id, world.tick(), Motor{1.0f, 1.0f}, false});
  };
  step.start();
  now += 3'000'000;
  answer(1);
  now += 2'000'000;
  answer(0);  // 5 ms after the frame, the last
  ASSERT_EQ(statuses.got.size(), 1u);
  EXPECT_EQ(statuses.got[0].tick_latency_us, 5000u);
  EXPECT_EQ(statuses.got[0].slowest_robot, 0u);
  EXPECT_EQ(statuses.got[0].deadlines_missed, 0u);
  answer(0);
  now += 250'000'000;  // robot 1 silent past the deadline
  step.on_timer();
  ASSERT_EQ(statuses.got.size(), 2u);
  EXPECT_EQ(statuses.got[1].tick_latency_us, 250'000u);
  EXPECT_EQ(statuses.got[1].slowest_robot, WorldStatus::kNoRobot);
  EXPECT_EQ(statuses.got[1].deadlines_missed, 1u);
}

}  // namespace
}  // namespace swarm::world
