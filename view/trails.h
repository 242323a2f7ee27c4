#pragma once
// Each robot's path over the last `window` ticks, from the views seen so
// far: bounded memory however long the watch. A view older than the last
// (a replay scrubbed backwards) or of another robot count starts afresh.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "core/arena_view.h"

namespace swarm::view {

struct TrailPoint {
  float x = 0, y = 0;
  uint64_t tick = 0;
};

class Trails {
 public:
  explicit Trails(uint64_t window_ticks) : window_(window_ticks) {}

  void add(const ArenaView& v);
  void clear() { paths_.clear(); }
  uint64_t window() const { return window_; }
  size_t robots() const { return paths_.size(); }
  // Oldest first; the newest is the last view's pose.
  const std::deque<TrailPoint>& of(size_t robot) const { return paths_[robot]; }

 private:
  uint64_t window_;
  uint64_t last_tick_ = 0;
  std::vector<std::deque<TrailPoint>> paths_;
};

}  // namespace swarm::view
