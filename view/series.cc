#include "view/series.h"

#include <algorithm>

namespace swarm::view {

double FitnessWindow::add(uint64_t tick, double fitness) {
  if (steps_.empty()) {
    first_ = tick;
  } else {
    const Step& last = steps_.back();
    area_ += last.value * double(tick - last_tick_);
  }
  last_tick_ = tick;
  steps_.push_back({tick, fitness});
  const uint64_t lo = std::max(first_, tick >= window_ ? tick - window_ : 0);
  // Whole steps that ended by `lo` leave the window.
  while (steps_.size() >= 2 && steps_[1].from <= lo) {
    area_ -= steps_[0].value * double(steps_[1].from - steps_[0].from);
    steps_.pop_front();
  }
  if (tick == lo) return fitness;
  const Step& front = steps_.front();
  const double inside = area_ - (lo > front.from ? front.value * double(lo - front.from) : 0.0);
  return inside / double(tick - lo);
}

bool point_of(const ArenaView& v, SeriesPoint* out) {
  if (v.minds.empty()) return false;
  double f = 0, tau = 0;
  for (const auto& m : v.minds) {
    f += m.fitness;
    tau += m.tau;
  }
  out->tick = v.tick;
  out->fitness = f / double(v.minds.size());
  out->mean_tau = tau / double(v.minds.size());
  out->known = true;
  return true;
}

void SeriesRing::push(const SeriesPoint& p) {
  points_.push_back(p);
  while (points_.size() > capacity_) points_.pop_front();
}

std::vector<SeriesPoint> thinned(const std::vector<SeriesPoint>& points, size_t upto, size_t most) {
  std::vector<SeriesPoint> out;
  if (points.empty() || most == 0) return out;
  upto = std::min(upto, points.size() - 1);
  const size_t n = upto + 1;
  if (n <= most) return {points.begin(), points.begin() + long(n)};
  out.reserve(most);
  for (size_t k = 0; k < most; ++k) out.push_back(points[most == 1 ? upto : k * upto / (most - 1)]);
  return out;
}

}  // namespace swarm::view
