#pragma once
// The monitor program's view of the world (apps/monitor.cpp): the world's
// latest status, whether it said the run is over, how many statuses came
// (the world lives while that grows), who answered last per tick, and the
// robots' gossip counters. Statuses at or past the run's end are no status
// of this run, nor those from the far future (MonitorNode counts both).

#include <cstdint>
#include <functional>

#include "core/bus.h"
#include "monitor/link_watch.h"
#include "core/tick_watch.h"

namespace swarm::monitor {

struct StatusWatch : StatusHandler {
  uint64_t run_ticks = 0;  // 0: unbounded
  // Whether a tick is plausible (MonitorNode::plausible_tick, which sees
  // each status first); unset: every tick.
  std::function<bool(uint64_t)> plausible;
  bool finished = false;
  uint64_t count = 0;
  WorldStatus last;
  TickWatch ticks;  // since the last live line
  LinkWatch links;  // the robots' gossip counters, whole run
  void on_status(const WorldStatus& s) override {
    if (run_ticks != 0 && s.tick >= run_ticks) return;
    if (plausible && !plausible(s.tick)) return;  // MonitorNode counts it
    last = s;
    ++count;
    ticks.on_status(s);
    if (s.finished) finished = true;
  }
};

}  // namespace swarm::monitor
