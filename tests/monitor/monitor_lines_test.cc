#include "monitor/monitor_lines.h"

#include <gtest/gtest.h>

#include "monitor/status_watch.h"

namespace swarm::monitor {
namespace {

TEST(MonitorLinesTest, TheLiveLineGivesRatesSinceTheLastLine) {
  LiveLine live;
  LiveNumbers n;
  n.tick = 1000;
  n.present = 4;
  n.robots = 5;
  n.fitness = 0.125;
  n.mean_tau = 300;
  n.gossip_sent_total = 200;
  n.gossip_loss = 0.25;
  n.reports = 7;
  n.ticks.ticks = 10;
  n.ticks.slowest = {{3, 4}};
  EXPECT_EQ(live.next(n, 2.0),
            "tick 1000  500 ticks/s  robots present 4/5  F=0.125  mean tau=300  gossip 100 msg/s, 25.0% lost  "
            "slowest robot 3 (40%)  reports 7");
  n.tick = 1500;
  n.gossip_sent_total = 100;  // a robot restarted: its counters began again
  n.ticks = {};
  const std::string second = live.next(n, 1.0);
  EXPECT_NE(second.find("tick 1500  500 ticks/s"), std::string::npos) << second;
  EXPECT_NE(second.find("gossip 0 msg/s"), std::string::npos) << second;
  EXPECT_NE(second.find("slowest robot -"), std::string::npos) << second;
}

TEST(MonitorLinesTest, ATickWaitsForItsReportsOnlySoLong) {
  ReportWait wait(2.0);
  EXPECT_FALSE(wait.overdue(0, 0.0));
  EXPECT_FALSE(wait.overdue(3, 1.0));
  EXPECT_FALSE(wait.overdue(3, 2.0));
  EXPECT_TRUE(wait.overdue(3, 2.5));   // 2.5 s since none waited
  EXPECT_FALSE(wait.overdue(1, 3.0));  // fewer waiting: a report came, the wait starts again
  EXPECT_FALSE(wait.overdue(2, 4.5));
  EXPECT_TRUE(wait.overdue(2, 5.5));
}

TEST(MonitorLinesTest, TheFinalLineNamesWhatWasDroppedAndTheWholeFolder) {
  MonitorCounters c;
  c.reports = 40;
  c.duplicates = 2;
  c.late = 1;
  c.beyond_run = 3;
  const std::string folder = "runs/" + std::string(600, 'x');
  c.reports_ahead = 4;
  c.statuses_ahead = 1;
  c.implausible = 6;
  const std::string line = final_line(30000, c, "malformed samples 5 (5 evaluation report)", 0.25, folder, 130);
  const std::string head =
      "monitor: 30000 ticks, 40 reports (1 late); dropped: 2 duplicates, 3 beyond the run's end, 4 reports and 1 "
      "statuses ahead of time, "
      "6 implausible, 0 unknown robot, 0 held over, malformed samples 5 (5 evaluation report); plateau F_W=0.2500 -> ";
  EXPECT_EQ(line.substr(0, head.size()), head);
  EXPECT_EQ(line.substr(line.size() - folder.size() - 20), folder + "; exit 130 (stopped)");
}

TEST(MonitorLinesTest, StatusesPastTheRunsEndAreNoneOfThisRun) {
  StatusWatch w;
  w.run_ticks = 100;
  WorldStatus s;
  s.tick = 99;
  s.finished = true;
  WorldStatus beyond;
  beyond.tick = 5'000'000;
  beyond.finished = true;
  w.on_status(beyond);
  EXPECT_EQ(w.count, 0u);
  EXPECT_FALSE(w.finished);
  w.on_status(s);
  EXPECT_EQ(w.count, 1u);
  EXPECT_TRUE(w.finished);
  EXPECT_EQ(w.last.tick, 99u);
}

}  // namespace
}  // namespace swarm::monitor
