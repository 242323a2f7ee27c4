#include "dds/dds_bus.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "dds_test_util.h"

namespace swarm::dds {
namespace {

using testing::eventually;

// Each test has a domain of its own so that tests running at once cannot
// hear each other.
BusDef def_for(uint32_t domain, uint32_t robots = 3) {
  BusDef d;
  d.domain = domain;
  d.robots = robots;
  d.listeners = false;  // the waitset path; the processes' listener path is
                        // exercised by tests/multiprocess
  return d;
}

struct FrameSink : FrameHandler {
  void on_frame(const Frame& f) override { frames.push_back(f); }
  std::vector<Frame> frames;
};
struct MotorSink : MotorHandler {
  void on_motor(const MotorCommand& m) override { motors.push_back(m); }
  std::vector<MotorCommand> motors;
};
struct ReportSink : ReportHandler, StatusHandler {
  void on_report(const EvaluationReport& r) override { reports.push_back(r); }
  void on_status(const WorldStatus& s) override { statuses.push_back(s); }
  std::vector<EvaluationReport> reports;
  std::vector<WorldStatus> statuses;
};

Frame frame(uint64_t tick, uint32_t robots) {
  Frame f;
  f.tick = tick;
  f.season = 2;
  f.sensors.assign(robots, Sensors{});
  for (uint32_t i = 0; i < robots; ++i) f.sensors[i][kSmell] = 0.25f * static_cast<float>(i);
  f.plants_eaten.assign(robots, 0);
  f.plants_eaten[1] = 2;
  return f;
}

// Robot `id` asks the world to join and has its answer: the world binds the
// robot's process to the id, the robot the world's process as its world.
void join(DdsBus& world, DdsBus& robot, uint32_t id, uint64_t nonce = 42) {
  bool answered = false;
  world.on_join = [&world](uint64_t n, uint32_t i, bool ready) { world.publish_join_reply(n, i, ready); };
  robot.on_join_reply = [&](uint64_t n, uint32_t i, bool) { answered = n == nonce && i == id; };
  ASSERT_TRUE(eventually(
      [&] {
        robot.publish_join(nonce, id, false);
        world.poll(DDS_MSECS(20));
        robot.poll(DDS_MSECS(20));
      },
      [&] { return answered; }));
}

// A world, a robot and a monitor on `domain`, each with a sink.
struct Roles {
  explicit Roles(uint32_t domain)
      : world(Role::kWorld, def_for(domain)), robot(Role::kRobot, def_for(domain)),
        monitor(Role::kMonitor, def_for(domain)) {
    robot.add(&frames);
    world.add(&motors);
    monitor.add(static_cast<ReportHandler*>(&mon));
    monitor.add(static_cast<StatusHandler*>(&mon));
  }
  // Once the world's lockstep knows `robots` robot processes, robot 1 joins.
  void start(uint32_t robots) {
    ASSERT_TRUE(eventually([&] { world.poll(DDS_MSECS(20)); }, [&] { return world.lockstep_matched() >= robots; }));
    join(world, robot, 1);
  }
  DdsBus world, robot, monitor;
  FrameSink frames;
  MotorSink motors;
  ReportSink mon;
};

TEST(DdsBusTest, FrameMotorReportAndStatusTravelBetweenRoles) {
  Roles roles(150);
  auto& [world, robot, monitor, frames, motors, mon] = roles;
  roles.start(1);

  // The world republishes until the robot has it (discovery may lag).
  ASSERT_TRUE(eventually(
      [&] {
        world.publish(frame(7, 3));
        robot.poll(DDS_MSECS(20));
      },
      [&] { return !frames.frames.empty(); }));
  const Frame& got = frames.frames.front();
  EXPECT_EQ(got.tick, 7u);
  EXPECT_EQ(got.season, 2);
  EXPECT_FLOAT_EQ(got.sensors[2][kSmell], 0.5f);
  EXPECT_EQ(got.plants_eaten[1], 2);

  EvaluationReport r;
  r.robot_id = 1;
  r.tick = 7;
  r.tau = 64;
  r.fitness = 3.125;
  r.genome_id = (1ull << 40) | 5;
  robot.publish(r);
  robot.publish(MotorCommand{1, 7, Motor{0.5f, -0.25f}, true});
  ASSERT_TRUE(eventually([&] { world.poll(DDS_MSECS(20)); }, [&] { return !motors.motors.empty(); }));
  EXPECT_EQ(motors.motors[0].robot_id, 1u);
  EXPECT_EQ(motors.motors[0].tick, 7u);
  EXPECT_FLOAT_EQ(motors.motors[0].motor.right, -0.25f);
  EXPECT_TRUE(motors.motors[0].reported);

  WorldStatus s;
  s.tick = 7;
  s.robots = 3;
  s.robots_present = 3;
  s.reports_total = 1;
  world.publish(s);
  ASSERT_TRUE(eventually([&] { monitor.poll(DDS_MSECS(20)); },
                         [&] { return !mon.reports.empty() && !mon.statuses.empty(); }));
  EXPECT_EQ(mon.reports[0], r);
  EXPECT_EQ(mon.statuses[0].reports_total, 1u);
  world.poll(DDS_MSECS(20));
  EXPECT_EQ(world.foreign(Drop::kJoin), 0u);  // its own answers are not another world's
}

// A robot speaks in a partition that names it (under DDS Security, all its
// certificate may write in): what it says there for another robot is
// dropped and counted, before trust on first use would have believed it
// (robot 2 has not spoken yet, and the monitor trusts the first to speak).
TEST(DdsBusTest, ARobotsPartitionLetsItSpeakForItselfOnly) {
  BusDef one = def_for(167);
  one.robot_id = 1;
  DdsBus world(Role::kWorld, def_for(167)), monitor(Role::kMonitor, def_for(167)), robot(Role::kRobot, one);
  ReportSink mon;
  monitor.add(static_cast<ReportHandler*>(&mon));
  std::vector<uint32_t> asked;
  world.on_join = [&](uint64_t, uint32_t id, bool) { asked.push_back(id); };
  const EvaluationReport mine = testing::report_of(1), theirs = testing::report_of(2);
  ASSERT_TRUE(eventually(
      [&] {
        robot.publish(theirs);
        robot.publish(mine);
        robot.publish_join(9, 2, false);
        robot.publish_join(8, 1, false);
        monitor.poll(DDS_MSECS(20));
        world.poll(DDS_MSECS(20));
      },
      [&] { return !mon.reports.empty() && !asked.empty(); }));
  for (const auto& r : mon.reports) EXPECT_EQ(r.robot_id, 1u);
  for (uint32_t id : asked) EXPECT_EQ(id, 1u);
  EXPECT_GE(monitor.foreign(Drop::kReport), 1u);
  EXPECT_GE(world.foreign(Drop::kJoin), 1u);
  EXPECT_NE(monitor.dropped_summary().find("from another process"), std::string::npos);
}

// Issue 33: a sample is believed for who wrote it. Motors for robot 1 from
// a process that did not join as it, frames and statuses from a second
// "world", and reports for robot 1 from another process are dropped and
// counted; the honest ones still pass.
TEST(DdsBusTest, SamplesAreBelievedForWhoWroteThem) {
  Roles roles(176);
  auto& [world, robot, monitor, frames, motors, mon] = roles;
  DdsBus rogue_world(Role::kWorld, def_for(176));
  DdsBus rogue_robot(Role::kRobot, def_for(176));
  roles.start(2);  // the robot and the rogue one

  // Frames: the rogue world's are dropped, the world's pass.
  ASSERT_TRUE(eventually(
      [&] {
        rogue_world.publish(frame(900, 3));
        robot.poll(DDS_MSECS(20));
      },
      [&] { return robot.foreign(Drop::kFrame) >= 1; }));
  ASSERT_TRUE(eventually(
      [&] {
        world.publish(frame(7, 3));
        robot.poll(DDS_MSECS(20));
      },
      [&] { return !frames.frames.empty(); }));
  for (const Frame& f : frames.frames) EXPECT_EQ(f.tick, 7u);

  // Motors for robot 1: the rogue's are dropped, robot 1's pass.
  ASSERT_TRUE(eventually(
      [&] {
        rogue_robot.publish(MotorCommand{1, 7, Motor{1.0f, 1.0f}, false});
        world.poll(DDS_MSECS(20));
      },
      [&] { return world.foreign(Drop::kMotor) >= 1; }));
  EXPECT_TRUE(motors.motors.empty());
  ASSERT_TRUE(eventually(
      [&] {
        robot.publish(MotorCommand{1, 7, Motor{0.5f, -0.25f}, false});
        world.poll(DDS_MSECS(20));
      },
      [&] { return !motors.motors.empty(); }));
  EXPECT_FLOAT_EQ(motors.motors[0].motor.right, -0.25f);

  // The monitor saw the join: robot 1's reports are the robot's only. The
  // first world it hears is the world (its status comes first here).
  WorldStatus s;
  s.tick = 7;
  s.robots = 3;
  ASSERT_TRUE(eventually(
      [&] {
        world.publish(s);
        monitor.poll(DDS_MSECS(20));
      },
      [&] { return !mon.statuses.empty(); }));
  EvaluationReport forged;
  forged.robot_id = 1;
  forged.tick = 8;
  forged.tau = 64;
  forged.fitness = 1e6;
  EvaluationReport honest;
  honest.robot_id = 1;
  honest.tick = 9;
  honest.tau = 64;
  ASSERT_TRUE(eventually(
      [&] {
        rogue_robot.publish(forged);
        rogue_world.publish(s);
        monitor.poll(DDS_MSECS(20));
      },
      [&] { return monitor.foreign(Drop::kReport) >= 1 && monitor.foreign(Drop::kStatus) >= 1; }));
  robot.publish(honest);
  ASSERT_TRUE(eventually([&] { monitor.poll(DDS_MSECS(20)); }, [&] { return !mon.reports.empty(); }));
  for (const EvaluationReport& r : mon.reports) EXPECT_EQ(r.tick, 9u);
  EXPECT_NE(monitor.dropped_summary().find("from another process"), std::string::npos) << monitor.dropped_summary();
}

// A robot restarted after a crash is a new process. The world's grant of
// its id can reach the monitor before its join does (CI, sanitized build:
// every report of the restarted robot was refused as from the crashed
// one). The restarted robot's reports are believed; the crashed one's, no
// longer.
TEST(DdsBusTest, ARestartedRobotIsBelievedWhenTheGrantOvertakesItsJoin) {
  Roles roles(162);
  auto& [world, robot, monitor, frames, motors, mon] = roles;
  roles.start(1);
  EvaluationReport r;
  r.robot_id = 1;
  r.tau = 64;
  r.tick = 5;
  ASSERT_TRUE(eventually(
      [&] {
        robot.publish(r);
        monitor.poll(DDS_MSECS(20));
      },
      [&] { return !mon.reports.empty(); }));

  // The grant first: the monitor has taken it before the new process exists.
  const uint64_t restart_nonce = 77;
  world.publish_join_reply(restart_nonce, 1, true);
  const SenderId crashed = monitor.speaker(1);
  ASSERT_TRUE(crashed.known());
  ASSERT_TRUE(eventually([&] { monitor.poll(DDS_MSECS(20)); }, [&] { return !monitor.speaker(1).known(); }));
  DdsBus restarted(Role::kRobot, def_for(162));
  ASSERT_TRUE(eventually([&] { world.poll(DDS_MSECS(20)); }, [&] { return world.lockstep_matched() >= 2; }));
  join(world, restarted, 1, restart_nonce);
  r.tick = 9;
  mon.reports.clear();
  ASSERT_TRUE(eventually(
      [&] {
        restarted.publish(r);
        monitor.poll(DDS_MSECS(20));
      },
      [&] { return !mon.reports.empty(); }));
  EXPECT_EQ(mon.reports[0].tick, 9u);
  EXPECT_EQ(monitor.foreign(Drop::kReport), 0u);
  EXPECT_NE(monitor.speaker(1), crashed);

  // The crashed process (still writing here) is another process now.
  r.tick = 13;
  ASSERT_TRUE(eventually(
      [&] {
        robot.publish(r);
        monitor.poll(DDS_MSECS(20));
      },
      [&] { return monitor.foreign(Drop::kReport) >= 1; }));
  for (const EvaluationReport& got : mon.reports) EXPECT_EQ(got.tick, 9u);
}

// Issue 33: two swarms on one domain, each with a run of its own, never
// hear each other. A robot's join reaches its run's world only, and the
// other world's frame writer never matches it (so nothing of it arrives,
// not even to be dropped).
TEST(DdsBusTest, TwoRunsOnOneDomainNeverHearEachOther) {
  BusDef a = def_for(163), b = def_for(163);
  a.net.run = "run-a";
  b.net.run = "run-b";
  DdsBus world_a(Role::kWorld, a), world_b(Role::kWorld, b), robot_a(Role::kRobot, a);
  FrameSink frames;
  robot_a.add(&frames);
  int heard_by_b = 0;
  world_b.on_join = [&](uint64_t, uint32_t, bool) { ++heard_by_b; };
  join(world_a, robot_a, 1);
  ASSERT_TRUE(eventually(
      [&] {
        world_a.publish(frame(7, 3));
        world_b.publish(frame(9, 3));
        robot_a.poll(DDS_MSECS(20));
        world_b.poll(DDS_MSECS(20));
      },
      [&] { return !frames.frames.empty(); }));
  EXPECT_EQ(world_a.lockstep_matched(), 1u);
  EXPECT_EQ(world_b.lockstep_matched(), 0u);
  EXPECT_EQ(heard_by_b, 0);
  for (const Frame& f : frames.frames) EXPECT_EQ(f.tick, 7u);
  EXPECT_EQ(robot_a.foreign(Drop::kFrame), 0u);
}

// Two worlds in one run on one domain (a user's mistake): each answers the
// robots' joins. The world says so and counts the other's answers.
TEST(DdsBusTest, ASecondWorldThatAnswersTheJoinsIsSaid) {
  Roles roles(161);
  DdsBus other(Role::kWorld, def_for(161));
  other.on_join = [&other](uint64_t n, uint32_t i, bool ready) { other.publish_join_reply(n, i, ready); };
  roles.start(1);
  ASSERT_TRUE(eventually(
      [&] {
        roles.robot.publish_join(43, 2, false);
        other.poll(DDS_MSECS(20));
        roles.world.poll(DDS_MSECS(20));
      },
      [&] { return roles.world.foreign(Drop::kJoin) >= 1; }));
  EXPECT_NE(roles.world.dropped_summary().find("join"), std::string::npos) << roles.world.dropped_summary();
}

// A robot that reads only its own slot: nonsense elsewhere in the frame does
// not concern it; nonsense in its slot drops the frame.
TEST(DdsBusTest, RobotChecksAndCopiesOnlyItsOwnSlot) {
  DdsBus world(Role::kWorld, def_for(156));
  DdsBus robot(Role::kRobot, def_for(156));
  robot.set_frame_slot(1);
  FrameSink frames;
  robot.add(&frames);
  ASSERT_TRUE(eventually([&] { world.poll(DDS_MSECS(20)); }, [&] { return world.lockstep_matched() >= 1; }));

  // Best-effort delivery of one frame: republished until `done`.
  auto publish_until = [&](const Frame& f, const std::function<bool()>& done) {
    return eventually(
        [&] {
          world.publish(f);
          robot.poll(DDS_MSECS(20));
        },
        done);
  };
  Frame other = frame(3, 3);
  other.sensors[0][0] = std::numeric_limits<float>::quiet_NaN();
  ASSERT_TRUE(publish_until(other, [&] { return !frames.frames.empty(); }));
  const Frame& got = frames.frames.front();
  EXPECT_EQ(got.tick, 3u);
  ASSERT_EQ(got.sensors.size(), 3u);
  EXPECT_EQ(got.sensors[1][kSmell], 0.25f);
  EXPECT_EQ(got.plants_eaten[1], 2);
  EXPECT_EQ(got.sensors[0][0], 0.0f);  // never copied
  EXPECT_EQ(robot.dropped(Drop::kFrame), 0u);

  Frame mine = frame(4, 3);
  mine.sensors[1][0] = std::numeric_limits<float>::quiet_NaN();
  ASSERT_TRUE(publish_until(mine, [&] { return robot.dropped(Drop::kFrame) >= 1; }));
  for (const Frame& f : frames.frames) EXPECT_NE(f.tick, 4u);
}

// Samples that decode to nonsense are dropped and counted; nothing crashes.
TEST(DdsBusTest, NonsenseSamplesAreDroppedAndCounted) {
  DdsBus world(Role::kWorld, def_for(152));
  DdsBus robot(Role::kRobot, def_for(152));
  DdsBus monitor(Role::kMonitor, def_for(152));
  FrameSink frames;
  ReportSink mon;
  robot.add(&frames);
  monitor.add(static_cast<ReportHandler*>(&mon));
  ASSERT_TRUE(eventually([&] { world.poll(DDS_MSECS(20)); }, [&] { return world.lockstep_matched() >= 1; }));

  Frame bad = frame(1, 3);
  bad.sensors[0][0] = std::numeric_limits<float>::quiet_NaN();
  Frame wrong_size = frame(1, 5);  // a frame for 5 robots in a swarm of 3
  ASSERT_TRUE(eventually(
      [&] {
        world.publish(bad);
        world.publish(wrong_size);
        robot.poll(DDS_MSECS(20));
      },
      [&] { return robot.dropped(Drop::kFrame) >= 2; }));
  EXPECT_TRUE(frames.frames.empty());

  EvaluationReport r;
  r.robot_id = 9;  // no such robot
  r.tau = 10;
  EvaluationReport nan_fitness;
  nan_fitness.robot_id = 0;
  nan_fitness.tau = 10;
  nan_fitness.fitness = std::nan("");
  ASSERT_TRUE(eventually(
      [&] {
        robot.publish(r);
        robot.publish(nan_fitness);
        monitor.poll(DDS_MSECS(20));
      },
      [&] { return monitor.dropped(Drop::kReport) >= 2; }));
  EXPECT_TRUE(mon.reports.empty());
}

// No handle leaks: after many buses come and go, no participant is left in
// the domain and a new bus still works.
TEST(DdsEntitiesTest, CreatingAndDestroyingManyLeavesNothingBehind) {
  for (int i = 0; i < 100; ++i) {
    DdsBus w(Role::kWorld, def_for(154));
    DdsBus r(Role::kRobot, def_for(154));
    DdsBus m(Role::kMonitor, def_for(154));
  }
  dds_entity_t pps[8];
  // The domain itself went with the last bus; looking it up finds nobody.
  EXPECT_EQ(dds_lookup_participant(154, pps, 8), 0);
  DdsBus w(Role::kWorld, def_for(154));
  EXPECT_EQ(dds_lookup_participant(154, pps, 8), 1);
}

}  // namespace
}  // namespace swarm::dds
