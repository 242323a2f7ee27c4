#include "monitor/swarm_metrics.h"

#include <gtest/gtest.h>

namespace swarm::monitor {
namespace {

EvaluationReport report(uint32_t robot, uint64_t tick, double fitness, uint32_t tau = 100) {
  EvaluationReport r;
  r.robot_id = robot;
  r.tick = tick;
  r.fitness = fitness;
  r.tau = tau;
  return r;
}

TEST(SwarmMetricsTest, FitnessIsMeanOfLatestEvaluationsWithZeroBeforeAny) {
  SwarmMetrics m(4, {10, 20}, {});
  m.on_report(report(0, 3, 8.0));
  m.on_report(report(1, 5, 4.0));
  m.advance_to(10);
  ASSERT_EQ(m.samples().size(), 1u);
  EXPECT_DOUBLE_EQ(m.samples()[0].fitness, 3.0);  // (8 + 4 + 0 + 0) / 4
}

TEST(SwarmMetricsTest, GossipTotalIsTheSumOfEachRobotsLatestCounter) {
  SwarmMetrics m(3, {10, 20}, {});
  EXPECT_EQ(m.gossip_sent_total(), 0u);
  auto r = report(0, 3, 1.0);
  r.gossip_sent = 5;
  m.on_report(r);
  r.gossip_sent = 7;  // robot 0 again: its counter replaces the old one
  m.on_report(r);
  r.robot_id = 2;
  r.gossip_sent = 4;
  m.on_report(r);
  EXPECT_EQ(m.gossip_sent_total(), 11u);  // before any sample row is due
}

TEST(SwarmMetricsTest, SmoothedFitnessIsExactIntegralOfStepFunction) {
  // One robot: F = 0 on [0,5), 10 on [5,25), 20 from 25 on. W = 20, step 10.
  SwarmMetrics m(1, {10, 20}, {});
  m.on_report(report(0, 5, 10.0));
  m.on_report(report(0, 25, 20.0));
  m.advance_to(40);
  const auto& s = m.samples();
  ASSERT_EQ(s.size(), 4u);
  EXPECT_DOUBLE_EQ(s[0].fitness_w, 50.0 / 10.0);           // T=10, window clipped to 10
  EXPECT_DOUBLE_EQ(s[1].fitness_w, 150.0 / 20.0);          // T=20: 0*5 + 10*15
  EXPECT_DOUBLE_EQ(s[2].fitness_w, (10.0 * 15 + 20.0 * 5) / 20.0);   // T=30: [10,30]
  EXPECT_DOUBLE_EQ(s[3].fitness_w, (10.0 * 5 + 20.0 * 15) / 20.0);   // T=40: [20,40]
}

TEST(SwarmMetricsTest, ReportAtSampleTickCountsInThatSample) {
  SwarmMetrics m(1, {10, 10}, {});
  m.on_report(report(0, 10, 6.0));
  m.advance_to(10);
  EXPECT_DOUBLE_EQ(m.samples()[0].fitness, 6.0);
  EXPECT_DOUBLE_EQ(m.samples()[0].fitness_w, 0.0);  // held for zero time
}

TEST(SwarmMetricsTest, PlateauAndConvergence) {
  // F rises 0, 1, 2, ..., 9 and stays; W = step so F_W = F of the previous interval.
  SwarmMetrics m(1, {10, 10}, {});
  for (int i = 1; i <= 9; ++i) m.on_report(report(0, 10 * i, i));
  m.advance_to(200);
  const auto r = m.overall(200);
  EXPECT_DOUBLE_EQ(r.plateau, 9.0);
  // F_W(T) = F on [T-10, T) = (T/10 - 1) for T <= 100; first >= 8.1 is 9 at T = 100.
  EXPECT_EQ(r.convergence, 100);
}

TEST(SwarmMetricsTest, PhasesIgnoreWindowsThatStraddleASwitch) {
  // Season 1 on [0,100), season 2 on [100,200). High fitness in season 1,
  // low in season 2: season 2's plateau must not see season 1's values.
  SwarmMetrics m(1, {10, 20}, {{0, 1}, {100, 2}});
  m.on_report(report(0, 1, 50.0));
  m.on_report(report(0, 100, 5.0));
  m.advance_to(200);
  const auto phases = m.per_phase(200);
  ASSERT_EQ(phases.size(), 2u);
  EXPECT_EQ(phases[0].season, 1);
  EXPECT_GT(phases[0].plateau, 45.0);
  EXPECT_EQ(phases[1].season, 2);
  EXPECT_DOUBLE_EQ(phases[1].plateau, 5.0);
  EXPECT_EQ(phases[1].convergence, 20);  // first counted sample is start + W
  EXPECT_EQ(m.samples()[9].season, 1);   // T = 100 closes season 1's interval
  EXPECT_EQ(m.samples()[10].season, 2);
}

TEST(SwarmMetricsTest, TauHistogramUsesOctaves) {
  EXPECT_EQ(tau_bin(31), 0);
  EXPECT_EQ(tau_bin(32), 1);
  EXPECT_EQ(tau_bin(63), 1);
  EXPECT_EQ(tau_bin(64), 2);
  EXPECT_EQ(tau_bin(2048), 7);
  EXPECT_EQ(tau_bin(1u << 30), kTauBins - 1);
  SwarmMetrics m(3, {10, 10}, {});
  m.on_report(report(0, 1, 1.0, 50));
  m.on_report(report(1, 1, 1.0, 3000));
  m.advance_to(10);
  EXPECT_DOUBLE_EQ(m.samples()[0].mean_tau, 1525.0);
  EXPECT_EQ(m.samples()[0].tau_hist[tau_bin(50)], 1u);
  EXPECT_EQ(m.samples()[0].tau_hist[tau_bin(3000)], 1u);
}

TEST(SwarmMetricsTest, PlantsPerTickFromWorldStatus) {
  SwarmMetrics m(1, {10, 10}, {});
  WorldStatus s;
  s.tick = 10;
  s.plants_eaten_total = 25;
  m.on_status(s);
  m.advance_to(10);
  EXPECT_DOUBLE_EQ(m.samples()[0].plants_per_tick, 2.5);
}

TEST(SwarmMetricsTest, RestoredStateContinuesIdentically) {
  SwarmMetrics a(2, {10, 30}, {});
  for (int i = 1; i < 20; ++i) a.on_report(report(i % 2, 7 * i, 1.5 * i));
  a.advance_to(140);
  SwarmMetrics b(2, {10, 30}, {});
  b.restore(a.state());
  for (auto* m : {&a, &b}) {
    for (int i = 20; i < 40; ++i) m->on_report(report(i % 2, 7 * i, 0.5 * i));
    m->advance_to(300);
  }
  ASSERT_EQ(a.samples().size(), b.samples().size());
  for (size_t i = 0; i < a.samples().size(); ++i) {
    EXPECT_EQ(a.samples()[i].fitness_w, b.samples()[i].fitness_w) << i;
  }
}

}  // namespace
}  // namespace swarm::monitor
