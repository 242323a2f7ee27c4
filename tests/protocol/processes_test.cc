// The distributed swarm's processes over a MemoryNet: what the shell tests
// of tests/multiprocess hold over DDS (their names in each comment), here
// without DDS, in virtual time.
#include <gtest/gtest.h>

#include <cctype>
#include <set>
#include <sstream>

#include "launch/run_loop.h"
#include "memory_swarm.h"
#include "util/text.h"

namespace swarm::test {
namespace {

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& line : util::split(text, '\n')) {
    if (!line.empty()) rows.push_back(util::split(line, ','));
  }
  return rows;
}

// Evaluations of `robot` in evaluations.csv (robot is its first column, the
// tick its second), optionally within [from, to).
size_t evaluations_of(const std::string& csv, uint32_t robot, uint64_t from = 0, uint64_t to = UINT64_MAX) {
  size_t n = 0;
  const auto rows = csv_rows(csv);
  for (size_t i = 1; i < rows.size(); ++i) {
    const uint64_t r = std::stoull(rows[i][0]), t = std::stoull(rows[i][1]);
    n += r == robot && t >= from && t < to ? 1 : 0;
  }
  return n;
}

size_t duplicated_evaluations(const std::string& csv) {
  std::set<std::pair<std::string, std::string>> seen;
  size_t dups = 0;
  const auto rows = csv_rows(csv);
  for (size_t i = 1; i < rows.size(); ++i) dups += seen.insert({rows[i][0], rows[i][1]}).second ? 0 : 1;
  return dups;
}

// "robot_node: robot 3: 468 evaluations published; ..." -> 468.
uint64_t published(const std::string& err) {
  const size_t end = err.find(" evaluations published");
  size_t begin = end;
  while (begin != std::string::npos && begin > 0 && std::isdigit(static_cast<unsigned char>(err[begin - 1]))) --begin;
  if (end == std::string::npos || begin == end) return UINT64_MAX;
  return std::stoull(err.substr(begin, end - begin));
}

// GossipOffMatchesOneProcessBitForBit: with gossip off and the same seed,
// the processes' run files are the one-process runner's, bit for bit.
TEST(ProcessesTest, AGossipOffSwarmWritesTheOneProcessRunsFilesBitForBit) {
  MemorySwarm swarm(R"(robots: 5
ticks: 4000
seasons: [3]
seed: 11
newscast { enabled: false }
output { sample_step: 500 window: 1000 evaluations: "all" }
)",
                    "same-as-one");
  Process& monitor = swarm.monitor();
  Process& world = swarm.world();
  std::vector<Process*> robots;
  for (uint32_t i = 0; i < 5; ++i) robots.push_back(&swarm.robot(i));
  EXPECT_EQ(world.join(), 0) << world.err();
  EXPECT_EQ(monitor.join(), 0) << monitor.err();
  for (Process* r : robots) EXPECT_EQ(r->join(), 0) << r->err();

  experiment::Setup one = swarm.setup();
  one.out_dir += "-one";
  launch::RunOptions opt;
  opt.progress = false;
  std::ostringstream log;
  std::atomic<bool> stop{false};
  ASSERT_EQ(launch::run_experiment(one, opt, stop, log), launch::kRunComplete) << log.str();
  const std::string evaluations = swarm.file("evaluations.csv");
  EXPECT_GE(csv_rows(evaluations).size(), 20u);
  std::string one_ev, one_ts;
  ASSERT_TRUE(util::read_file(one.out_dir + "/evaluations.csv", &one_ev));
  ASSERT_TRUE(util::read_file(one.out_dir + "/timeseries.csv", &one_ts));
  EXPECT_EQ(evaluations, one_ev);
  EXPECT_EQ(swarm.file("timeseries.csv"), one_ts);
  std::filesystem::remove_all(one.out_dir);
}

// ADuplicateIdIsRefused: a robot started with an id another running robot
// holds is refused with exit status 2 and says why; the run goes on with
// the first holder, and a stopped world ends everyone.
TEST(ProcessesTest, AnIdHeldByARunningRobotIsRefused) {
  MemorySwarm swarm(R"(robots: 2
ticks: 10000000
seasons: [2]
seed: 7
tau { fixed: 64 }
output { sample_step: 500 window: 1000 evaluations: "all" }
)",
                    "duplicate-id");
  Process& monitor = swarm.monitor();
  Process& world = swarm.world();
  Process& r0 = swarm.robot(0);
  Process& r1 = swarm.robot(1);
  Process* dup = nullptr;
  {
    MemoryNet::Sleeper test(swarm.net());
    test.sleep_for(1.0);  // robot 1 holds its id and runs
    dup = &swarm.robot(1);
  }
  EXPECT_EQ(dup->join(), 2) << dup->err();
  EXPECT_NE(dup->err().find("refused id 1: another robot process holds it"), std::string::npos) << dup->err();
  EXPECT_TRUE(swarm.logged("join refused (asked for 1)"));
  {
    MemoryNet::Sleeper test(swarm.net());
    test.sleep_for(0.5);  // robot 1 reports on
    world.stop();
  }
  EXPECT_EQ(world.join(), 130) << world.err();
  EXPECT_NE(world.err().find("exit 130 (stopped)"), std::string::npos) << world.err();
  EXPECT_EQ(monitor.join(), 0) << monitor.err();
  EXPECT_EQ(r0.join(), 0) << r0.err();
  EXPECT_EQ(r1.join(), 0) << r1.err();
  EXPECT_GE(evaluations_of(swarm.file("evaluations.csv"), 1), 10u);
}

// ARobotRestartedAtOnceIsLetBackIn: kill -9 of a robot, started again at
// once: it asks for its id while the world still counts the killed process
// present, is refused, asks again once the world has moved past that tick's
// deadline, resumes from its checkpoint and runs to the end; no evaluation
// is lost or written twice.
TEST(ProcessesTest, ARobotRestartedAtOnceIsRefusedThenLetBackIn) {
  MemorySwarm swarm(R"(robots: 4
ticks: 30000
seasons: [1]
seed: 4
tau { fixed: 64 }
output { sample_step: 1000 window: 2000 evaluations: "all" }
)",
                    "restart-at-once");
  Process& monitor = swarm.monitor();
  Process& world = swarm.world([](world::WorldProcessDef& d) { d.deadline_ns = 5'000'000'000; });
  std::vector<Process*> robots;
  for (uint32_t i = 0; i < 4; ++i) robots.push_back(&swarm.robot(i));
  // Robot 3 dies on the frame of tick 2000.
  struct KillAt : FrameHandler {
    MemorySwarm* swarm;
    MemoryLink* link;
    bool done = false;
    void on_frame(const Frame& f) override {
      if (!done && f.tick >= 2000) {
        done = true;
        swarm->kill(*link);
      }
    }
  } kill_at;
  kill_at.swarm = &swarm;
  kill_at.link = &robots[3]->link();
  robots[3]->link().add(&kill_at);
  Process* again = nullptr;
  swarm.supervise([&](uint32_t id) { again = &swarm.robot(id); }, robots);
  ASSERT_EQ(robots[3]->join(), Process::kKilled);
  ASSERT_NE(again, nullptr);
  EXPECT_EQ(world.join(), 0) << world.err();
  EXPECT_EQ(monitor.join(), 0) << monitor.err();
  EXPECT_EQ(again->join(), 0) << again->err();
  for (int i = 0; i < 3; ++i) EXPECT_EQ(robots[i]->join(), 0) << robots[i]->err();
  EXPECT_TRUE(swarm.logged("join refused (asked for 3)")) << "the restarted robot asked after the killed one was absent";
  EXPECT_TRUE(swarm.logged("resumed from checkpoint"));
  const std::string ev = swarm.file("evaluations.csv");
  EXPECT_EQ(duplicated_evaluations(ev), 0u);
  EXPECT_EQ(evaluations_of(ev, 3), published(again->err())) << again->err();
  EXPECT_GE(evaluations_of(ev, 3, 2000), 100u);
}

// PlannedCrashesKillAndRestartRobotsOverDds: the experiment's crash entries
// kill the robots the seed picks (as kill -9, on the frame of their crash
// tick); started again at once, they wait until their restart tick and
// resume, or, killed for good, exit 0. The monitor sees them absent and
// loses and duplicates no evaluation.
TEST(ProcessesTest, PlannedCrashesKillRobotsThatComeBackAtTheirRestartTick) {
  MemorySwarm swarm(R"(robots: 6
ticks: 20000
seasons: [1]
seed: 3
tau { fixed: 64 }
output { sample_step: 500 window: 1000 evaluations: "all" }
crash { robots: 2 at_tick: 3000 restart_tick: 7000 }
crash { robots: 1 at_tick: 5000 }
)",
                    "planned-crash");
  const auto plan = experiment::robot_process_def(swarm.setup()).crashes;
  ASSERT_EQ(plan.size(), 2u);
  Process& monitor = swarm.monitor();
  Process& world = swarm.world();
  std::vector<Process*> robots;
  for (uint32_t i = 0; i < 6; ++i) robots.push_back(&swarm.robot(i));
  std::map<uint32_t, Process*> again;
  swarm.supervise([&](uint32_t id) { again[id] = &swarm.robot(id); }, robots);
  EXPECT_EQ(world.join(), 0) << world.err();
  EXPECT_EQ(monitor.join(), 0) << monitor.err();
  ASSERT_EQ(again.size(), 3u);
  const std::string ev = swarm.file("evaluations.csv");
  for (uint32_t id : plan[0].ids) {
    ASSERT_EQ(again.count(id), 1u);
    EXPECT_EQ(again[id]->join(), 0) << again[id]->err();
    EXPECT_EQ(evaluations_of(ev, id, 3000, 7000), 0u) << "robot " << id << " reported while dead";
    EXPECT_GE(evaluations_of(ev, id, 7000), 20u);
    EXPECT_EQ(evaluations_of(ev, id), published(again[id]->err()));
  }
  const uint32_t for_good = plan[1].ids[0];
  EXPECT_EQ(again[for_good]->join(), 0);
  EXPECT_NE(again[for_good]->err().find("was killed for good by the experiment"), std::string::npos);
  EXPECT_EQ(evaluations_of(ev, for_good, 5000), 0u);
  EXPECT_GE(evaluations_of(ev, for_good, 0, 5000), 20u);
  EXPECT_EQ(duplicated_evaluations(ev), 0u);
  EXPECT_TRUE(swarm.logged("resumed from checkpoint"));
  EXPECT_NE(swarm.file("summary.json").find("\"complete\": true"), std::string::npos);
}

// AKilledMonitorRestartedLosesNothing: kill -9 of the monitor mid-run, and
// a monitor started again on the same run folder while the run goes on: it
// continues from its checkpoint, the robots replay the reports it missed,
// and its files are those of a monitor that never died.
TEST(ProcessesTest, AKilledMonitorRestartedLosesNothing) {
  MemorySwarm swarm(R"(robots: 4
ticks: 30000
seasons: [1]
seed: 3
tau { fixed: 64 }
output { sample_step: 500 window: 1000 evaluations: "all" }
)",
                    "monitor-restart");
  Process& monitor = swarm.monitor();
  Process& world = swarm.world([](world::WorldProcessDef& d) { d.deadline_ns = 50'000'000; });
  std::vector<Process*> robots;
  for (uint32_t i = 0; i < 4; ++i) robots.push_back(&swarm.robot(i));
  // Killed once it has checkpointed (each second of its clock) and taken
  // the status of tick 15,000.
  struct KillAt : StatusHandler {
    MemorySwarm* swarm;
    MemoryLink* link;
    bool done = false;
    void on_status(const WorldStatus& s) override {
      if (!done && s.tick >= 15000) {
        done = true;
        swarm->kill(*link);
      }
    }
  } kill_at;
  kill_at.swarm = &swarm;
  kill_at.link = &monitor.link();
  monitor.link().add(&kill_at);
  EXPECT_EQ(monitor.join(), Process::kKilled);
  Process* again = nullptr;
  {
    MemoryNet::Sleeper test(swarm.net());
    swarm.release_holds();
    test.sleep_for(0.2);  // the run goes on without a monitor: 2,000 ticks
    again = &swarm.monitor();
  }
  EXPECT_EQ(world.join(), 0) << world.err();
  EXPECT_EQ(again->join(), 0) << again->err();
  for (Process* r : robots) EXPECT_EQ(r->join(), 0) << r->err();
  EXPECT_TRUE(swarm.logged("resumed from the checkpoint at tick"));
  const std::string ev = swarm.file("evaluations.csv");
  EXPECT_EQ(duplicated_evaluations(ev), 0u);
  for (uint32_t r = 0; r < 4; ++r) EXPECT_EQ(evaluations_of(ev, r), published(robots[r]->err())) << "robot " << r;
  // One row per 500 ticks, in order.
  const auto ts = csv_rows(swarm.file("timeseries.csv"));
  ASSERT_EQ(ts.size(), 61u);
  for (size_t i = 1; i < ts.size(); ++i) EXPECT_EQ(ts[i][0], std::to_string(500 * i));
  EXPECT_NE(swarm.file("summary.json").find("\"complete\": true"), std::string::npos);
}

// A robot whose world never answers says so and exits 1 after its join
// timeout, of its own clock: no real 30 s pass.
TEST(ProcessesTest, ARobotWhoseWorldNeverAnswersGivesUpAfterItsJoinTimeout) {
  MemorySwarm swarm("robots: 2\nticks: 1000\n", "no-world");
  Process& robot = swarm.robot(0);
  EXPECT_EQ(robot.join(), 1);
  EXPECT_NE(robot.err().find("no world server answered within 30 s"), std::string::npos) << robot.err();
  EXPECT_GE(swarm.net().now_s(), 30.0);
  EXPECT_LT(swarm.net().now_s(), 31.0);
}

// AnEarlyRobotWaitsForTheWorldsStart: a robot ready long before the others
// waits for the world's first frame as long as the world lives, past its
// own idle bound; and a world killed before its first frame still ends it,
// with a reason.
TEST(ProcessesTest, AnEarlyRobotWaitsForTheWorldsStartAndAKilledWorldEndsIt) {
  const std::string experiment = R"(robots: 2
ticks: 2000
seasons: [2]
seed: 5
tau { fixed: 64 }
output { sample_step: 500 window: 1000 evaluations: "none" }
)";
  const auto early = [](robot::RobotProcessDef& d) {
    d.idle_s = 2;
    d.discovery_s = 1;
  };
  {
    MemorySwarm swarm(experiment, "early-robot");
    Process& monitor = swarm.monitor();
    Process& world = swarm.world();
    Process& r0 = swarm.robot(0, early);
    Process* r1 = nullptr;
    {
      MemoryNet::Sleeper test(swarm.net());
      test.sleep_for(4.0);  // robot 0 waits past its idle bound
      EXPECT_FALSE(r0.done()) << "robot 0 gave up while the world waited: " << r0.err();
      r1 = &swarm.robot(1);
    }
    EXPECT_EQ(world.join(), 0) << world.err();
    EXPECT_EQ(monitor.join(), 0) << monitor.err();
    EXPECT_EQ(r0.join(), 0) << r0.err();
    EXPECT_EQ(r1->join(), 0) << r1->err();
    EXPECT_TRUE(swarm.logged("starting with 2 of 2 robots"));
  }
  MemorySwarm swarm(experiment, "early-robot-world-killed");
  Process& monitor = swarm.monitor();
  Process& world = swarm.world();
  Process& r0 = swarm.robot(0, early);
  {
    MemoryNet::Sleeper test(swarm.net());
    test.sleep_for(1.0);
    std::lock_guard<std::mutex> l(world.link().mutex());
    world.link().sever();
  }
  EXPECT_EQ(world.join(), Process::kKilled);
  EXPECT_EQ(r0.join(), 1) << r0.err();
  EXPECT_NE(r0.err().find("the world is gone"), std::string::npos) << r0.err();
  monitor.stop();
  EXPECT_EQ(monitor.join(), 130) << monitor.err();
}

}  // namespace
}  // namespace swarm::test
