#include "inspect/topic_rates.h"

#include <algorithm>
#include <cmath>

namespace swarm::inspect {

void TopicRates::on_sample(const std::string& topic, double t_s, uint64_t bytes) {
  Acc& a = acc_[topic];
  if (a.paused) {
    a.paused = false;
    ++a.bursts;
  } else {
    const double dt = std::max(0.0, t_s - a.last);
    if (a.intervals == 0) a.min = a.max = dt;
    a.min = std::min(a.min, dt);
    a.max = std::max(a.max, dt);
    a.sum += dt;
    a.sum2 += dt * dt;
    ++a.intervals;
  }
  a.last = t_s;
  ++a.n;
  a.bytes += bytes;
  a.size_max = std::max(a.size_max, bytes);
}

std::vector<TopicRate> TopicRates::rows(double now_s, const std::vector<std::string>& topics) const {
  const double span = std::max(1e-9, now_s - start_);
  std::vector<TopicRate> out;
  auto row = [&](const std::string& name) {
    TopicRate r;
    r.topic = name;
    const auto it = acc_.find(name);
    if (it != acc_.end()) {
      const Acc& a = it->second;
      r.samples = a.n;
      r.sampled = a.sampled;
      r.bursts = a.bursts;
      r.rate_hz = static_cast<double>(a.n) / span;
      r.size_mean = a.n ? static_cast<double>(a.bytes) / static_cast<double>(a.n) : 0.0;
      r.bytes_per_s = static_cast<double>(a.bytes) / span;
      if (a.sampled) {
        r.rate_hz = a.sum > 0 ? static_cast<double>(a.intervals) / a.sum : 0.0;
        r.bytes_per_s = r.rate_hz * r.size_mean;
      }
      r.size_max = a.size_max;
      if (a.intervals > 0) {
        const double k = static_cast<double>(a.intervals);
        const double mean = a.sum / k;
        r.interval_min_ms = 1000.0 * a.min;
        r.interval_max_ms = 1000.0 * a.max;
        r.interval_std_ms = 1000.0 * std::sqrt(std::max(0.0, a.sum2 / k - mean * mean));
      }
    }
    out.push_back(r);
  };
  for (const std::string& t : topics) row(t);
  for (const auto& [name, a] : acc_) {
    if (std::find(topics.begin(), topics.end(), name) == topics.end()) row(name);
  }
  return out;
}

}  // namespace swarm::inspect
