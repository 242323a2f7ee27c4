#pragma once
// Gossip links as the robots count them (RobotStats, core/link_stats.h):
// for each directed pair (from, to), what `from` sent to `to` and what `to`
// received, lost, got twice or out of order, and the one-way latency,
// during the watch (the latest counts minus the first seen from each robot).
// For the monitor's live line and swarm_inspect's `links` and `robots`.
// Pure: stats in, rows out.

#include <cstdint>
#include <map>
#include <vector>

#include "core/messages.h"

namespace swarm::monitor {

struct LinkRow {
  uint32_t from = 0, to = 0;
  uint64_t sent = 0;        // counted by `from`
  uint64_t received = 0;    // the rest counted by `to`
  uint64_t lost = 0;
  uint64_t duplicated = 0;
  uint64_t reordered = 0;
  double latency_mean_us = 0.0;  // over the watch
  double latency_max_us = 0.0;   // since `to` started (a maximum has no difference)
  double loss() const { return received + lost ? static_cast<double>(lost) / (received + lost) : 0.0; }
};

class LinkWatch {
 public:
  void on_stats(const RobotStats& s);
  // Every pair either side has counted something for, by (from, to).
  std::vector<LinkRow> rows() const;
  // Over all links: lost / (received + lost); 0 before anything came.
  double loss() const;
  // The robots' FaultyRadio counts, summed over their latest stats.
  FaultCounters fault_totals() const;
  // The robots' latest stats, by id.
  const std::map<uint32_t, RobotStats>& latest() const { return latest_; }
  void reset() { *this = LinkWatch(); }

 private:
  std::map<uint32_t, RobotStats> first_, latest_;
};

}  // namespace swarm::monitor
