#include "monitor/tick_watch.h"

#include <algorithm>
#include <bit>

namespace swarm::monitor {
namespace {

int bucket_of(uint64_t us) {
  if (us == 0) return 0;
  return std::min(TickWatch::kBuckets - 1, static_cast<int>(std::bit_width(us)) - 1);
}

}  // namespace

void TickWatch::on_status(const WorldStatus& s) {
  if (s.finished) return;  // the final status repeats the last tick
  if (!have_first_) {
    have_first_ = true;
    // The count before this tick: a deadline of this very tick is counted.
    deadlines_first_ = s.slowest_robot == WorldStatus::kNoRobot && s.deadlines_missed > 0
                           ? s.deadlines_missed - 1
                           : s.deadlines_missed;
    present_min_ = present_max_ = s.robots_present;
  }
  ++ticks_;
  deadlines_last_ = std::max(deadlines_last_, s.deadlines_missed);
  sum_us_ += static_cast<double>(s.tick_latency_us);
  max_us_ = std::max(max_us_, s.tick_latency_us);
  ++hist_[bucket_of(s.tick_latency_us)];
  if (s.slowest_robot != WorldStatus::kNoRobot) ++last_[s.slowest_robot];
  robots_ = s.robots;
  present_min_ = std::min(present_min_, s.robots_present);
  present_max_ = std::max(present_max_, s.robots_present);
  present_last_ = s.robots_present;
}

TickWatch::Summary TickWatch::summary(size_t top) const {
  Summary out;
  out.ticks = ticks_;
  out.deadlines_missed = ticks_ ? deadlines_last_ - std::min(deadlines_last_, deadlines_first_) : 0;
  out.mean_us = ticks_ ? sum_us_ / static_cast<double>(ticks_) : 0.0;
  out.max_us = max_us_;
  out.histogram = hist_;
  // Quantiles from the histogram: the upper edge of the bucket that holds
  // them (capped at the maximum seen), so they are bounds, not estimates.
  const auto quantile = [&](double q) -> uint64_t {
    if (ticks_ == 0) return 0;
    const auto want = static_cast<uint64_t>(q * static_cast<double>(ticks_ - 1)) + 1;
    uint64_t seen = 0;
    for (int k = 0; k < kBuckets; ++k) {
      seen += hist_[k];
      if (seen >= want) return std::min<uint64_t>(max_us_, (uint64_t{2} << k) - 1);
    }
    return max_us_;
  };
  out.p50_us = quantile(0.50);
  out.p90_us = quantile(0.90);
  out.p99_us = quantile(0.99);
  out.slowest.assign(last_.begin(), last_.end());
  std::sort(out.slowest.begin(), out.slowest.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second > b.second : a.first < b.first;
  });
  if (out.slowest.size() > top) out.slowest.resize(top);
  out.robots = robots_;
  out.present_min = present_min_;
  out.present_max = present_max_;
  out.present_last = present_last_;
  return out;
}

}  // namespace swarm::monitor
