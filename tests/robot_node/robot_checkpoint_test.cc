// The robot process's checkpoint: saved at every K-th evaluation end, a
// fresh robot resumed from it continues bit-identically with the same count
// of published reports and the same last report; a file that cannot be used
// is an error that names it, never a silent fresh start.
#include "robot_node/robot_checkpoint.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "core/bus.h"
#include "robot_state.pb.h"
#include "test_util.h"

namespace swarm::robot {
namespace {

namespace fs = std::filesystem;

struct Motors : MotorHandler {
  std::vector<Motor> got;
  void on_motor(const MotorCommand& m) override { got.push_back(m.motor); }
};

RobotDef small_def() {
  RobotDef def;
  def.evolution.self_adaptive_tau = false;
  def.evolution.tau_min = 20;
  def.evolution.fixed_tau = 20;
  return def;
}

// One robot on the toy task, driven frame by frame over an in-memory bus.
class Driven {
 public:
  explicit Driven(uint64_t seed) : robot_(0, small_def(), seed, nullptr, {}), node_(&robot_, &bus_) {
    bus_.add(&motors_);
  }
  void run(uint64_t frames) {
    for (uint64_t k = 0; k < frames; ++k, ++tick_) {
      Frame f;
      f.tick = tick_;
      f.sensors = {task_.sense()};
      f.plants_eaten = {plants_};
      node_.on_frame(f);
      plants_ = task_.eat(motors_.got.back());
    }
  }
  std::string state() const {
    proto::RobotState s;
    robot_.save(&s);
    return s.SerializeAsString();
  }
  Robot robot_;
  InMemoryBus bus_;
  RobotNode node_;
  Motors motors_;
  testing::ToyTask task_{42};
  uint64_t tick_ = 0;
  int plants_ = 0;
};

class RobotCheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("robot_checkpoint_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RobotCheckpointTest, AResumedRobotContinuesBitIdentically) {
  Driven a(5);
  RobotCheckpoint ca(dir_.string(), 0, 3);
  std::vector<uint64_t> saved_at;
  a.node_.before_report = [&](const EvaluationReport& r) {
    ASSERT_EQ(ca.on_report(a.robot_, r), "");
    if (ca.published() % 3 == 0) saved_at.push_back(ca.published());
  };
  a.run(1000);
  EXPECT_GT(ca.published(), 20u);
  ASSERT_FALSE(saved_at.empty());
  EXPECT_TRUE(fs::exists(ca.path()));
  ASSERT_EQ(ca.save(a.robot_, a.node_.last_report()), "");  // as on SIGTERM

  Driven b(999);  // another seed: everything must come from the file
  RobotCheckpoint cb(dir_.string(), 0, 3);
  bool resumed = false;
  ASSERT_EQ(cb.resume(&b.robot_, &b.node_, &resumed), "");
  EXPECT_TRUE(resumed);
  EXPECT_EQ(cb.published(), ca.published());
  EXPECT_EQ(b.node_.last_report(), a.node_.last_report());
  EXPECT_EQ(b.state(), a.state());
  b.task_ = a.task_;
  b.tick_ = a.tick_;
  b.plants_ = a.plants_;
  const size_t from = a.motors_.got.size();
  a.run(500);
  b.run(500);
  ASSERT_EQ(b.motors_.got.size(), 500u);
  for (size_t k = 0; k < 500; ++k) ASSERT_EQ(b.motors_.got[k], a.motors_.got[from + k]) << k;
}

TEST_F(RobotCheckpointTest, NoFileIsAFreshStart) {
  Driven a(5);
  RobotCheckpoint c(dir_.string(), 4, 1);
  bool resumed = true;
  EXPECT_EQ(c.resume(&a.robot_, &a.node_, &resumed), "");
  EXPECT_FALSE(resumed);
  EXPECT_EQ(c.published(), 0u);
  EXPECT_EQ(c.path(), (dir_ / "robot-4.pb").string());
}

TEST_F(RobotCheckpointTest, AFileThatCannotBeUsedIsAnErrorNamingIt) {
  fs::create_directories(dir_);
  std::ofstream(dir_ / "robot-0.pb") << "not a checkpoint at all \x01\x02\xff";
  Driven a(5);
  RobotCheckpoint c(dir_.string(), 0, 1);
  bool resumed = false;
  const std::string why = c.resume(&a.robot_, &a.node_, &resumed);
  EXPECT_NE(why.find("robot-0.pb"), std::string::npos) << why;
  EXPECT_FALSE(resumed);
}

}  // namespace
}  // namespace swarm::robot
