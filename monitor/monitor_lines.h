#pragma once
// What the monitor program (apps/monitor.cpp) says while it watches and when
// it ends: the live line with its rates, the final line, and when a tick
// whose reports do not all come is taken without them.

#include <cstdint>
#include <string>

#include "monitor/monitor_node.h"
#include "core/tick_watch.h"

namespace swarm::monitor {

// The numbers of one live line, as the watch has them now.
struct LiveNumbers {
  uint64_t tick = 0;
  uint32_t present = 0, robots = 0;
  double fitness = 0, mean_tau = 0;
  uint64_t gossip_sent_total = 0;  // the robots' latest reports, summed
  double gossip_loss = 0;          // 0..1, the robots' own counters
  uint64_t reports = 0;
  TickWatch::Summary ticks;  // since the last line: who answered last
};

// Rates between lines: ticks/s and gossip messages/s from the latest
// reports, not from the time series (its rows are output.sample_step apart,
// and a rate from them read 0 between rows).
class LiveLine {
 public:
  // The line for `n`, `dt` seconds after the last one.
  std::string next(const LiveNumbers& n, double dt);

 private:
  uint64_t last_tick_ = 0, last_gossip_ = 0;
};

// A robot died with a report in flight: its tick waits for it no longer
// than `wait_s`, measured from when the count of waiting ticks last fell.
class ReportWait {
 public:
  explicit ReportWait(double wait_s) : wait_s_(wait_s) {}
  // `waiting` ticks wait for reports at `now_s`: whether to take them now.
  bool overdue(size_t waiting, double now_s);

 private:
  double wait_s_, since_ = 0;
  size_t last_waiting_ = 0;
};

// The last line on stderr: ticks, reports, what was dropped by reason,
// F_W, the run folder, and the exit status with its meaning.
// `malformed`: the bus's words (DdsBus::dropped_summary).
std::string final_line(uint64_t ticks_done, const MonitorCounters& c, const std::string& malformed, double plateau,
                       const std::string& out_dir, int exit_status);

}  // namespace swarm::monitor
