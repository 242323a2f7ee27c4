#include "monitor/monitor_node.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace swarm::monitor
