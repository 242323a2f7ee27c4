#pragma once
// The side panel's curves (swarm_view's page): F, the mean over robots of
// their last evaluation's fitness, its mean F_W over the last W ticks
// (monitor/swarm_metrics.h's measure: exact, F being a step function
// between samples), and the mean tau, from views with the robots' minds.
// Bounded: a live watch keeps the newest points, a replay thins its own.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "core/arena_view.h"

namespace swarm::view {

struct SeriesPoint {
  uint64_t tick = 0;
  double fitness = 0, fitness_w = 0, mean_tau = 0;
  bool known = false;  // the view held the minds (a live robot's may not have come yet)
  friend bool operator==(const SeriesPoint&, const SeriesPoint&) = default;
};

// F_W(T) = (1/W) * integral over [T - W, T] of F (clipped to the first
// sample), in O(1) per sample however many the window holds.
class FitnessWindow {
 public:
  explicit FitnessWindow(uint64_t window_ticks) : window_(window_ticks) {}
  // REQUIRES: ticks non-decreasing. Returns F_W at `tick`.
  double add(uint64_t tick, double fitness);

 private:
  struct Step {
    uint64_t from;
    double value;
  };
  uint64_t window_;
  uint64_t first_ = 0, last_tick_ = 0;
  std::deque<Step> steps_;
  double area_ = 0;  // integral from steps_.front().from to the last tick
};

// F and mean tau of one view; false when it holds no minds.
bool point_of(const ArenaView& v, SeriesPoint* out);

// The newest `capacity` points (a live watch: memory bounded however long).
class SeriesRing {
 public:
  explicit SeriesRing(size_t capacity) : capacity_(capacity) {}
  void push(const SeriesPoint& p);
  void clear() { points_.clear(); }
  const std::deque<SeriesPoint>& points() const { return points_; }

 private:
  size_t capacity_;
  std::deque<SeriesPoint> points_;
};

// points[0 .. upto] thinned to at most `most` (evenly by index, the first
// and point `upto` kept), for a replay's panel at its position.
std::vector<SeriesPoint> thinned(const std::vector<SeriesPoint>& points, size_t upto, size_t most);

}  // namespace swarm::view
