#include "monitor/monitor_lines.h"

#include <cstdio>

#include "util/text.h"

namespace swarm::monitor {

std::string LiveLine::next(const LiveNumbers& n, double dt) {
  const double tps = dt > 0 && n.tick >= last_tick_ ? static_cast<double>(n.tick - last_tick_) / dt : 0;
  const double gps =
      dt > 0 && n.gossip_sent_total >= last_gossip_ ? static_cast<double>(n.gossip_sent_total - last_gossip_) / dt : 0;
  last_tick_ = n.tick;
  last_gossip_ = n.gossip_sent_total;
  // The robot whose motor came last most often since the last line.
  std::string slowest = "-";
  if (!n.ticks.slowest.empty() && n.ticks.ticks > 0) {
    slowest = std::to_string(n.ticks.slowest.front().first) + " (" +
              std::to_string(100 * n.ticks.slowest.front().second / n.ticks.ticks) + "%)";
  }
  char line[320];
  std::snprintf(line, sizeof line,
                "tick %llu  %.0f ticks/s  robots present %u/%u  F=%.3f  mean tau=%.0f  "
                "gossip %.0f msg/s, %.1f%% lost  slowest robot %s  reports %llu",
                static_cast<unsigned long long>(n.tick), tps, n.present, n.robots, n.fitness, n.mean_tau, gps,
                100.0 * n.gossip_loss, slowest.c_str(), static_cast<unsigned long long>(n.reports));
  return line;
}

bool ReportWait::overdue(size_t waiting, double now_s) {
  if (waiting == 0 || waiting < last_waiting_) since_ = now_s;
  last_waiting_ = waiting;
  return waiting > 0 && now_s - since_ > wait_s_;
}

std::string final_line(uint64_t ticks_done, const MonitorCounters& c, const std::string& malformed, double plateau,
                       const std::string& out_dir, int exit_status) {
  char line[512];
  std::snprintf(line, sizeof line,
                "monitor: %llu ticks, %llu reports (%llu late); dropped: %llu duplicates, %llu beyond the run's end, "
                "%llu reports and %llu statuses ahead of time, %llu implausible, %llu unknown robot, "
                "%llu held over, ",
                static_cast<unsigned long long>(ticks_done), static_cast<unsigned long long>(c.reports),
                static_cast<unsigned long long>(c.late), static_cast<unsigned long long>(c.duplicates),
                static_cast<unsigned long long>(c.beyond_run), static_cast<unsigned long long>(c.reports_ahead),
                static_cast<unsigned long long>(c.statuses_ahead),
                static_cast<unsigned long long>(c.implausible), static_cast<unsigned long long>(c.unknown_robot),
                static_cast<unsigned long long>(c.held_over));
  char fw[64];
  std::snprintf(fw, sizeof fw, "; plateau F_W=%.4f -> ", plateau);
  return line + malformed + fw + out_dir + "; " + util::exit_meaning(exit_status);  // a path of any length
}

}  // namespace swarm::monitor
