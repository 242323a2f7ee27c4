#include "monitor/monitor_node.h"

#include "monitor/monitor_checkpoint.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace swarm::monitor {
namespace {

EvaluationReport report(uint32_t robot, uint64_t tick, double fitness) {
  EvaluationReport r;
  r.robot_id = robot;
  r.tick = tick;
  r.fitness = fitness;
  r.tau = 50;
  return r;
}

WorldStatus status(uint64_t tick, uint64_t reports_total) {
  WorldStatus s;
  s.tick = tick;
  s.reports_total = reports_total;
  return s;
}

// The same reports and statuses, once in lockstep order (one process) and
// once shuffled as DDS may deliver them: identical metrics.
TEST(MonitorNodeTest, OutOfOrderArrivalGivesTheSameMetricsAsLockstep) {
  MonitorNode a(3, {10, 20}, {}, nullptr);
  MonitorNode b(3, {10, 20}, {}, nullptr);
  // Lockstep: reports of tick t, then status t.
  uint64_t total = 0;
  for (uint64_t t = 0; t < 60; ++t) {
    if (t % 7 == 3) {
      a.on_report(report(t % 3, t, 0.1 * t));
      ++total;
    }
    a.on_status(status(t, total));
  }
  // As DDS may deliver: statuses first, reports late, robots interleaved
  // arbitrarily (here: robot 2's, then 1's, then 0's); one robot's reports
  // keep their order (one reliable writer).
  total = 0;
  std::vector<EvaluationReport> reports;
  for (uint64_t t = 0; t < 60; ++t) {
    if (t % 7 == 3) {
      reports.push_back(report(t % 3, t, 0.1 * t));
      ++total;
    }
    b.on_status(status(t, total));
  }
  EXPECT_GT(b.statuses_waiting(), 0u);
  for (int robot = 2; robot >= 0; --robot) {
    for (const auto& r : reports) {
      if (r.robot_id == static_cast<uint32_t>(robot)) b.on_report(r);
    }
  }
  EXPECT_EQ(b.statuses_waiting(), 0u);
  ASSERT_EQ(a.metrics().samples().size(), b.metrics().samples().size());
  for (size_t i = 0; i < a.metrics().samples().size(); ++i) {
    EXPECT_EQ(a.metrics().samples()[i].fitness_w, b.metrics().samples()[i].fitness_w) << i;
  }
  EXPECT_EQ(b.counters().late, 0u);
}

TEST(MonitorNodeTest, DuplicateReportsAreDroppedAndCounted) {
  MonitorNode m(2, {10, 10}, {}, nullptr);
  m.on_report(report(1, 5, 2.0));
  m.on_report(report(1, 5, 2.0));  // a restarted robot republishing
  m.on_report(report(1, 3, 9.0));  // older than what we have
  m.on_report(report(7, 5, 1.0));  // no such robot
  m.on_status(status(10, 1));
  EXPECT_EQ(m.counters().reports, 1u);
  EXPECT_EQ(m.counters().duplicates, 2u);
  EXPECT_EQ(m.counters().unknown_robot, 1u);
  EXPECT_DOUBLE_EQ(m.metrics().samples().at(0).fitness, 1.0);  // (2 + 0) / 2
}

// A report or status of a tick the run cannot reach (a forged one) is
// dropped and counted: it neither holds back the robot's real reports as
// "copies" nor makes the monitor write rows up to its tick.
TEST(MonitorNodeTest, ReportsAndStatusesBeyondTheRunAreDropped) {
  MonitorNode m(2, {10, 10}, {}, nullptr);
  m.set_run_ticks(100);
  m.on_report(report(1, 1000000000000000ull, 5.0));
  m.on_status(status(5010000, 0));
  m.on_report(report(1, 5, 2.0));  // the robot's real report still counts
  m.on_status(status(10, 1));
  EXPECT_EQ(m.counters().beyond_run, 2u);
  EXPECT_EQ(m.counters().reports, 1u);
  EXPECT_EQ(m.counters().duplicates, 0u);
  ASSERT_EQ(m.metrics().samples().size(), 1u);  // the sample at 10, none up to 5,010,000
  EXPECT_DOUBLE_EQ(m.metrics().samples().at(0).fitness, 1.0);
}

TEST(MonitorNodeTest, StatusWaitsForItsReportsUnlessForced) {
  MonitorNode m(1, {10, 10}, {}, nullptr);
  m.on_status(status(10, 1));  // the world counted one report we do not have
  EXPECT_EQ(m.metrics().samples().size(), 0u);
  m.force_pending();
  EXPECT_EQ(m.counters().statuses_forced, 1u);
  ASSERT_EQ(m.metrics().samples().size(), 1u);
  m.on_report(report(0, 8, 4.0));  // arrives after its tick was taken
  EXPECT_EQ(m.counters().late, 1u);
}

// A monitor that dies mid-run and one started again from its checkpoint,
// fed what the robots replay (their recent reports, the written ones
// again): the same samples as a monitor that never died. A report pending
// at the checkpoint (its status not yet taken) is not in it, so its replay
// counts.
TEST(MonitorNodeTest, AResumedMonitorGivesTheSameSamplesAsOneThatNeverDied) {
  std::vector<EvaluationReport> reports;
  std::vector<WorldStatus> statuses;
  uint64_t total = 0;
  for (uint64_t t = 0; t < 80; ++t) {
    if (t % 5 == 2) {
      reports.push_back(report(static_cast<uint32_t>(t % 3), t, 0.1 * static_cast<double>(t)));
      ++total;
    }
    statuses.push_back(status(t, total));
  }
  const auto feed = [&](MonitorNode& m, uint64_t from, uint64_t to) {
    for (uint64_t t = from; t < to; ++t) {
      for (const auto& r : reports) {
        if (r.tick == t) m.on_report(r);
      }
      m.on_status(statuses[t]);
    }
  };
  MonitorNode whole(3, {10, 20}, {}, nullptr);
  feed(whole, 0, 80);

  MonitorNode first(3, {10, 20}, {}, nullptr);
  feed(first, 0, 37);
  // Robot 0's report of tick 42 received before the crash, its status not taken.
  for (const auto& r : reports) {
    if (r.tick == 42) first.on_report(r);
  }
  EXPECT_EQ(first.counters().reports, 8u);  // ticks 2, 7, ..., 32 and 42
  proto::MonitorCheckpoint cp;
  save_monitor_checkpoint(first.resume_state(), {123, 456}, &cp);
  proto::MonitorCheckpoint parsed;
  ASSERT_TRUE(parsed.ParseFromString(cp.SerializeAsString()));
  MonitorNode::ResumeState rs;
  OutputOffsets at;
  ASSERT_EQ(load_monitor_checkpoint(parsed, 3, &rs, &at), "");
  EXPECT_EQ(at.timeseries, 123u);
  EXPECT_EQ(at.evaluations, 456u);
  EXPECT_NE(load_monitor_checkpoint(parsed, 4, &rs, &at), "");  // another swarm

  MonitorNode resumed(3, {10, 20}, {}, nullptr);
  ASSERT_EQ(load_monitor_checkpoint(parsed, 3, &rs, &at), "");
  resumed.resume(rs);
  // The replay: every robot's reports so far, again; then the run goes on
  // (statuses 37..39 were missed while no monitor ran).
  for (const auto& r : reports) {
    if (r.tick < 45) resumed.on_report(r);
  }
  for (const auto& r : reports) {
    if (r.tick >= 45) resumed.on_report(r);
  }
  for (uint64_t t = 40; t < 80; ++t) resumed.on_status(statuses[t]);
  EXPECT_GT(resumed.counters().duplicates, 0u);
  ASSERT_EQ(resumed.metrics().samples().size(), whole.metrics().samples().size());
  for (size_t i = 0; i < whole.metrics().samples().size(); ++i) {
    EXPECT_EQ(resumed.metrics().samples()[i].fitness_w, whole.metrics().samples()[i].fitness_w) << i;
    EXPECT_EQ(resumed.metrics().samples()[i].tick, whole.metrics().samples()[i].tick) << i;
  }
  EXPECT_EQ(resumed.metrics().evaluations(), whole.metrics().evaluations());
}

// A report as a robot makes it: fitness 100 plants / tau.
EvaluationReport honest(uint32_t robot, uint64_t tick, uint32_t tau, uint32_t plants) {
  EvaluationReport r = report(robot, tick, 100.0 * plants / tau);
  r.tau = tau;
  r.plants = plants;
  r.genome_fitness = r.fitness;
  return r;
}

TEST(MonitorNodeTest, AReportNoHonestEvaluationCanGiveIsDroppedAndCounted) {
  ReportLimits limits{50, 3000, 100.0 * 30};  // 30 plants in the arena
  EXPECT_EQ(implausible_report(honest(0, 99, 100, 7), limits, UINT64_MAX), "");
  EXPECT_EQ(implausible_report(honest(0, 199, 100, 7), limits, 99), "");
  EvaluationReport forged = honest(0, 99, 100, 7);
  forged.fitness = 1e300;
  EXPECT_NE(implausible_report(forged, limits, UINT64_MAX).find("is not 100 x 7 plants / tau 100"),
            std::string::npos);
  EXPECT_NE(implausible_report(honest(0, 99, 100, 3001), limits, UINT64_MAX).find("above what plants allow"),
            std::string::npos);
  EXPECT_NE(implausible_report(honest(0, 99, 20, 1), limits, UINT64_MAX).find("tau 20 outside [50, 3000]"),
            std::string::npos);
  forged = honest(0, 99, 100, 7);
  forged.genome_fitness = 999'999;
  EXPECT_NE(implausible_report(forged, limits, UINT64_MAX).find("genome fitness"), std::string::npos);
  EXPECT_NE(implausible_report(honest(0, 50, 100, 7), limits, UINT64_MAX).find("cannot end at tick 50"),
            std::string::npos);
  EXPECT_NE(implausible_report(honest(0, 150, 100, 7), limits, 99).find("after the previous one ended at 99"),
            std::string::npos);

  MonitorNode m(1, {10, 20}, {}, nullptr);
  m.set_report_limits(limits);
  m.on_report(honest(0, 99, 100, 7));
  forged = honest(0, 199, 100, 7);
  forged.fitness = 1e300;
  m.on_report(forged);
  m.on_report(honest(0, 199, 100, 8));  // the real one, after the forged: taken
  EXPECT_EQ(m.counters().reports, 2u);
  EXPECT_EQ(m.counters().implausible, 1u);
  EXPECT_EQ(m.counters().duplicates, 0u);
}

TEST(MonitorNodeTest, TicksFurtherAheadThanTheSwarmCanStepAreDroppedAndCounted) {
  MonitorNode m(2, {10, 20}, {}, nullptr);
  m.set_run_ticks(30'000);
  double now = 0;
  m.bound_ticks([&now] { return now; });
  m.on_status(status(0, 0));
  now = 0.001;
  WorldStatus forged = status(29'999, 0);
  forged.finished = true;
  m.on_status(forged);
  m.on_report(report(1, 5'000, 1.0));  // a report from the future, else the robot's next would be "duplicates"
  EXPECT_EQ(m.counters().statuses_ahead, 1u);
  EXPECT_EQ(m.counters().reports_ahead, 1u);
  EXPECT_FALSE(m.plausible_tick(29'999));
  EXPECT_TRUE(m.plausible_tick(1));
  m.on_report(report(1, 1, 1.0));
  EXPECT_EQ(m.counters().reports, 1u);
  EXPECT_EQ(m.counters().duplicates, 0u);
}

// Issue 33: a monitor started again from a checkpoint at tick 5,000 while
// the swarm is at 60,000. The robots replay every report since, at once;
// judged against the checkpoint's tick, all past 5,100 were "further than
// the swarm can be" and lost. Held until the world's first status, each
// one is taken.
TEST(MonitorNodeTest, ARestartedMonitorJudgesTicksFromTheWorldsStatusNotItsCheckpoint) {
  std::vector<EvaluationReport> reports;
  for (uint64_t t = 999; t < 60'000; t += 1000) {
    for (uint32_t robot = 0; robot < 2; ++robot) reports.push_back(report(robot, t + robot, 1.0));
  }
  const auto count_to = [&](uint64_t tick) {
    return static_cast<uint64_t>(
        std::count_if(reports.begin(), reports.end(), [&](const EvaluationReport& r) { return r.tick <= tick; }));
  };
  MonitorNode first(2, {10, 20}, {}, nullptr);
  for (const auto& r : reports) {
    if (r.tick <= 5'000) first.on_report(r);
  }
  first.on_status(status(5'000, count_to(5'000)));
  ASSERT_EQ(first.counters().reports, 10u);

  MonitorNode resumed(2, {10, 20}, {}, nullptr);
  resumed.resume(first.resume_state());
  resumed.set_run_ticks(100'000);
  double now = 0;
  resumed.bound_ticks([&now] { return now; });
  EXPECT_TRUE(resumed.plausible_tick(60'000));  // no view of time yet
  now = 0.01;
  for (const auto& r : reports) resumed.on_report(r);  // the replay, before any status
  EXPECT_EQ(resumed.reports_held(), reports.size());
  EXPECT_EQ(resumed.counters().reports, 0u);
  resumed.on_status(status(60'000, count_to(60'000)));
  EXPECT_EQ(resumed.reports_held(), 0u);
  EXPECT_EQ(resumed.counters().reports_ahead, 0u);
  EXPECT_EQ(resumed.counters().duplicates, 10u);  // those written before the crash
  EXPECT_EQ(resumed.counters().reports, reports.size() - 10);
  EXPECT_EQ(resumed.metrics().evaluations(), reports.size());
  // From the world's tick on, the bound holds as before.
  resumed.on_report(report(0, 90'000, 1.0));
  EXPECT_EQ(resumed.counters().reports_ahead, 1u);
}

// Reports before the world's first status are held within a bound; past
// it they are dropped and counted, never held without end.
TEST(MonitorNodeTest, ReportsBeforeTheFirstStatusAreHeldWithinABound) {
  MonitorNode m(1, {10, 20}, {}, nullptr);
  double now = 0;
  m.bound_ticks([&now] { return now; });
  for (uint64_t t = 0; t < MonitorNode::kHeldPerRobot + 5; ++t) m.on_report(report(0, 100 + t, 1.0));
  EXPECT_EQ(m.reports_held(), MonitorNode::kHeldPerRobot);
  EXPECT_EQ(m.counters().held_over, 5u);
  m.finish(2'000);  // no status ever came: judged against the run's end
  EXPECT_EQ(m.reports_held(), 0u);
  EXPECT_EQ(m.counters().reports, MonitorNode::kHeldPerRobot);
}

}  // namespace
}  // namespace swarm::monitor
