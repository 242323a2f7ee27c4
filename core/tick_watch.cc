#include "core/tick_watch.h"

#include "core/saturating.h"

#include <algorithm>
#include <bit>

namespace swarm {
namespace {

int bucket_of(uint64_t us) {
  if (us == 0) return 0;
  return std::min(TickWatch::kBuckets - 1, static_cast<int>(std::bit_width(us)) - 1);
}

void present(LockstepWindow& w, uint32_t min, uint32_t max, uint32_t last, bool first) {
  w.present_min = first ? min : std::min(w.present_min, min);
  w.present_max = first ? max : std::max(w.present_max, max);
  w.present_last = last;
}

}  // namespace

void TickWatch::on_status(const WorldStatus& s) {
  if (s.finished) return;  // the final status repeats the last tick
  if (!have_deadlines_) {
    have_deadlines_ = true;
    // The count before this tick: a deadline of this very tick is counted.
    deadlines_first_ = s.slowest_robot == WorldStatus::kNoRobot && s.deadlines_missed > 0
                           ? s.deadlines_missed - 1
                           : s.deadlines_missed;
  }
  present(w_, s.robots_present, s.robots_present, s.robots_present, w_.ticks == 0);
  ++w_.ticks;
  w_.tick = s.tick;
  w_.deadlines_missed = std::max(w_.deadlines_missed, s.deadlines_missed - std::min(s.deadlines_missed, deadlines_first_));
  w_.sum_us += s.tick_latency_us;
  w_.max_us = std::max(w_.max_us, s.tick_latency_us);
  ++w_.histogram[bucket_of(s.tick_latency_us)];
  if (s.slowest_robot != WorldStatus::kNoRobot) ++last_[s.slowest_robot];
  w_.robots = s.robots;
}

void TickWatch::add(const LockstepWindow& in) {
  // A window holds at most the ticks up to its last (a forged one claimed
  // 4.6e18); sums saturate (core/saturating.h).
  if (in.ticks == 0 || in.ticks - 1 > in.tick) return;
  present(w_, in.present_min, in.present_max, in.present_last, w_.ticks == 0);
  add_to(w_.ticks, in.ticks);
  w_.tick = std::max(w_.tick, in.tick);
  add_to(w_.sum_us, in.sum_us);
  w_.max_us = std::max(w_.max_us, in.max_us);
  for (size_t k = 0; k < in.histogram.size() && k < w_.histogram.size(); ++k) add_to(w_.histogram[k], in.histogram[k]);
  for (const auto& [robot, n] : in.last) add_to(last_[robot], n);
  add_to(w_.deadlines_missed, in.deadlines_missed);
  w_.robots = in.robots;
}

LockstepWindow TickWatch::window() const {
  LockstepWindow w = w_;
  w.last.assign(last_.begin(), last_.end());
  return w;
}

TickWatch::Summary TickWatch::summary(size_t top) const {
  Summary out;
  const uint64_t n = w_.ticks;
  out.ticks = n;
  out.deadlines_missed = w_.deadlines_missed;
  out.mean_us = n ? static_cast<double>(w_.sum_us) / static_cast<double>(n) : 0.0;
  out.max_us = w_.max_us;
  out.histogram = w_.histogram;
  // Quantiles from the histogram: the upper edge of the bucket that holds
  // them (capped at the maximum seen), so they are bounds, not estimates.
  const auto quantile = [&](double q) -> uint64_t {
    if (n == 0) return 0;
    const auto want = static_cast<uint64_t>(q * static_cast<double>(n - 1)) + 1;
    uint64_t seen = 0;
    for (int k = 0; k < kBuckets; ++k) {
      seen += w_.histogram[k];
      if (seen >= want) return std::min<uint64_t>(w_.max_us, (uint64_t{2} << k) - 1);
    }
    return w_.max_us;
  };
  out.p50_us = quantile(0.50);
  out.p90_us = quantile(0.90);
  out.p99_us = quantile(0.99);
  out.slowest.assign(last_.begin(), last_.end());
  std::sort(out.slowest.begin(), out.slowest.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second > b.second : a.first < b.first;
  });
  if (out.slowest.size() > top) out.slowest.resize(top);
  out.robots = w_.robots;
  out.present_min = w_.present_min;
  out.present_max = w_.present_max;
  out.present_last = w_.present_last;
  return out;
}

}  // namespace swarm
