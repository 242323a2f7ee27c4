#pragma once
// The lockstep as the world's statuses tell it (WorldStatus::tick_latency_us,
// slowest_robot, deadlines_missed): the wait per tick as a histogram and
// quantiles, which robots' motors came last most often, deadlines missed and
// robots absent. For the monitor's live line and swarm_inspect's `ticks`.
// Pure: statuses in, a summary out.

#include <array>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "common/messages.h"

namespace swarm::monitor {

class TickWatch {
 public:
  // Histogram bucket k holds waits in [2^k, 2^(k+1)) microseconds (k = 0
  // also holds 0); the last bucket everything longer.
  static constexpr int kBuckets = 24;

  void on_status(const WorldStatus& s);

  struct Summary {
    uint64_t ticks = 0;              // statuses seen
    uint64_t deadlines_missed = 0;   // during the watch
    uint64_t p50_us = 0, p90_us = 0, p99_us = 0, max_us = 0;
    double mean_us = 0.0;
    // (robot, ticks it was the last to answer), most first.
    std::vector<std::pair<uint32_t, uint64_t>> slowest;
    std::array<uint64_t, kBuckets> histogram{};
    uint32_t robots = 0, present_min = 0, present_max = 0, present_last = 0;
  };
  // `top`: how many of the slowest robots to list.
  Summary summary(size_t top = 5) const;
  // Forget what was seen: the next summary covers what comes from now on.
  void reset() { *this = TickWatch(); }
  uint64_t ticks() const { return ticks_; }

 private:
  uint64_t ticks_ = 0;
  bool have_first_ = false;
  uint64_t deadlines_first_ = 0, deadlines_last_ = 0;
  double sum_us_ = 0.0;
  uint64_t max_us_ = 0;
  std::array<uint64_t, kBuckets> hist_{};
  std::map<uint32_t, uint64_t> last_;  // robot -> times its motor came last
  uint32_t robots_ = 0, present_min_ = 0, present_max_ = 0, present_last_ = 0;
};

}  // namespace swarm::monitor
