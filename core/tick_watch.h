#pragma once
// The lockstep as the world's statuses tell it (WorldStatus::tick_latency_us,
// slowest_robot, deadlines_missed): the wait per tick as a histogram and
// quantiles, which robots' motors came last most often, deadlines missed and
// robots absent. Fed status by status (the world, the monitor's live line),
// or window by window (swarm_inspect, from the world's swarm_lockstep: one
// sample a second instead of one a tick). Pure.

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "core/messages.h"

namespace swarm {

class TickWatch {
 public:
  static constexpr int kBuckets = LockstepWindow::kBuckets;

  void on_status(const WorldStatus& s);
  // Adds a window another watch made (window()), as if its statuses came here.
  void add(const LockstepWindow& w);

  struct Summary {
    uint64_t ticks = 0;              // statuses seen
    uint64_t deadlines_missed = 0;   // during the watch
    uint64_t p50_us = 0, p90_us = 0, p99_us = 0, max_us = 0;
    double mean_us = 0.0;
    // (robot, ticks it was the last to answer), most first.
    std::vector<std::pair<uint32_t, uint64_t>> slowest;
    std::vector<uint64_t> histogram = std::vector<uint64_t>(kBuckets, 0);
    uint32_t robots = 0, present_min = 0, present_max = 0, present_last = 0;
  };
  // `top`: how many of the slowest robots to list.
  Summary summary(size_t top = 5) const;
  // What was seen as one window (for swarm_lockstep).
  LockstepWindow window() const;
  // Forget what was seen: the next summary covers what comes from now on.
  void reset() { *this = TickWatch(); }
  uint64_t ticks() const { return w_.ticks; }

 private:
  LockstepWindow w_;
  std::map<uint32_t, uint64_t> last_;   // robot -> times its motor came last
  bool have_deadlines_ = false;
  uint64_t deadlines_first_ = 0;        // the count before the first tick seen
};

}  // namespace swarm
