#include "core/memory_link.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace swarm {
namespace {

constexpr int64_t kMs = 1'000'000;

struct Frames : FrameHandler {
  std::vector<std::pair<uint64_t, double>> seen;  // (tick, arrival)
  MemoryLink* link = nullptr;
  void on_frame(const Frame& f) override { seen.emplace_back(f.tick, link->now_s()); }
};

struct Reports : ReportHandler {
  std::vector<uint64_t> ticks;
  void on_report(const EvaluationReport& r) override { ticks.push_back(r.tick); }
};

EvaluationReport report(uint32_t robot, uint64_t tick) {
  EvaluationReport r;
  r.robot_id = robot;
  r.tick = tick;
  return r;
}

// A 30 s poll with nothing to take returns after 30 s of the net's time,
// and no more real time than it takes to run.
TEST(MemoryLinkTest, APollWithNothingToTakeTakesItsTimeoutInVirtualTimeOnly) {
  MemoryNet net;
  MemoryLink robot(net, Role::kRobot, 2);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(robot.poll(30'000 * kMs), 0);
  EXPECT_DOUBLE_EQ(robot.now_s(), 30.0);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
}

// A frame reaches every robot, after the net's latency, and a robot's
// motor reaches the world.
TEST(MemoryLinkTest, FramesReachEveryRobotAfterTheLatencyAndMotorsTheWorld) {
  MemoryNet net(100'000);
  MemoryLink world(net, Role::kWorld, 2), r0(net, Role::kRobot, 2), r1(net, Role::kRobot, 2);
  Frames f0, f1;
  f0.link = &r0;
  f1.link = &r1;
  r0.add(&f0);
  r1.add(&f1);
  struct Motors : MotorHandler {
    std::atomic<int> n{0};
    void on_motor(const MotorCommand&) override { ++n; }
  } motors;
  world.add(&motors);
  Frame f;
  f.tick = 7;
  world.publish(f);
  r1.publish(MotorCommand{1, 7, {}, false});
  // Each robot's thread waits a while, then is done with its link.
  std::thread t0([&] {
    r0.poll(10 * kMs);
    r0.close();
  });
  std::thread t1([&] {
    r1.poll(10 * kMs);
    r1.close();
  });
  // The world waits until the motor is in (dispatched on the net's thread).
  std::unique_lock<std::mutex> lock(world.mutex());
  EXPECT_TRUE(world.wait_until(lock, [&] { return motors.n == 1; }, 1000 * kMs));
  EXPECT_DOUBLE_EQ(world.now_s(), 0.0001);
  lock.unlock();
  world.close();
  t0.join();
  t1.join();
  for (const Frames* got : {&f0, &f1}) {
    ASSERT_EQ(got->seen.size(), 1u);
    EXPECT_EQ(got->seen[0].first, 7u);
    EXPECT_DOUBLE_EQ(got->seen[0].second, 0.0001);
  }
}

// Reports wait for the monitor's poll; a monitor that joins late is sent
// what the robots alive still hold (their last 1000), in order.
TEST(MemoryLinkTest, AMonitorThatJoinsLateIsSentTheRobotsLastThousandReports) {
  MemoryNet net;
  MemoryLink robot(net, Role::kRobot, 1);
  for (uint64_t t = 0; t < 1200; ++t) robot.publish(report(0, t));
  MemoryLink monitor(net, Role::kMonitor, 1);
  Reports got;
  monitor.add(&got);
  std::thread r([&] {
    robot.poll(100 * kMs);
    robot.close();
  });
  while (got.ticks.size() < 1000) ASSERT_GT(monitor.poll(50 * kMs), 0) << got.ticks.size();
  monitor.close();
  r.join();
  EXPECT_EQ(got.ticks.size(), 1000u);
  EXPECT_EQ(got.ticks.front(), 200u);
  EXPECT_EQ(got.ticks.back(), 1199u);
  for (size_t i = 1; i < got.ticks.size(); ++i) ASSERT_EQ(got.ticks[i], got.ticks[i - 1] + 1);
}

// Severed (a kill -9), a link sends nothing, its peers see it gone, and its
// own thread's next wait throws.
TEST(MemoryLinkTest, ASeveredLinkIsGoneForItsPeersAndItsThreadUnwinds) {
  MemoryNet net;
  MemoryLink world(net, Role::kWorld, 2), r0(net, Role::kRobot, 2), r1(net, Role::kRobot, 2);
  EXPECT_EQ(world.lockstep_matched(), 2u);
  EXPECT_EQ(r0.lockstep_matched(), 1u);
  struct Motors : MotorHandler {
    std::atomic<int> n{0};
    void on_motor(const MotorCommand&) override { ++n; }
  } motors;
  world.add(&motors);
  {
    std::lock_guard<std::mutex> l(r1.mutex());
    r1.sever();
  }
  EXPECT_EQ(world.lockstep_matched(), 1u);
  EXPECT_THROW(r1.poll(10 * kMs), LinkSevered);
  r1.publish(MotorCommand{1, 0, {}, false});
  r0.publish(MotorCommand{0, 0, {}, false});
  r0.close();
  std::unique_lock<std::mutex> lock(world.mutex());
  EXPECT_TRUE(world.wait_until(lock, [&] { return motors.n >= 1; }, 100 * kMs));
  EXPECT_FALSE(world.wait_until(lock, [&] { return motors.n >= 2; }, 100 * kMs));
  EXPECT_EQ(motors.n, 1);
}

// Time moves on only when every thread waits: a Sleeper that holds it
// keeps a robot's 10 s poll from ending until it sleeps itself.
TEST(MemoryLinkTest, TimeStandsStillWhileAnyThreadRuns) {
  MemoryNet net;
  MemoryLink robot(net, Role::kRobot, 1);
  MemoryNet::Sleeper test(net);
  std::atomic<bool> done{false};
  std::thread t([&] {
    robot.poll(10'000 * kMs);
    done = true;
    robot.close();
  });
  // The robot's thread waits; the test's runs: no time passes.
  for (int i = 0; i < 50 && !done; ++i) std::this_thread::yield();
  EXPECT_FALSE(done);
  EXPECT_DOUBLE_EQ(net.now_s(), 0.0);
  test.sleep_for(25.0);
  t.join();
  EXPECT_TRUE(done);
  EXPECT_DOUBLE_EQ(net.now_s(), 25.0);
}

}  // namespace
}  // namespace swarm
