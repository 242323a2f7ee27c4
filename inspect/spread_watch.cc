#include "inspect/spread_watch.h"

#include <algorithm>

namespace swarm::inspect {
namespace {

double quantile(std::vector<uint64_t> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
  return static_cast<double>(v[k]);
}

}  // namespace

void SpreadWatch::on_message(uint32_t from, uint32_t to, uint64_t tick,
                             const std::vector<uint64_t>& genomes, double t_s) {
  for (uint64_t id : genomes) {
    auto [it, first] = genomes_.try_emplace(id);
    Genome& g = it->second;
    if (first) {
      g.fresh = t_s >= warmup_;
      g.first_tick = tick;
    }
    g.first_tick = std::min(g.first_tick, tick);
    // The sender holds it; the receiver has it once the message is in.
    g.at.try_emplace(from, tick);
    g.at.try_emplace(to, tick);
  }
}

SpreadWatch::Summary SpreadWatch::summary(uint32_t robots) const {
  Summary s;
  std::vector<uint64_t> half, all;
  const size_t want_half = (robots + 1) / 2;
  for (const auto& [id, g] : genomes_) {
    if (!g.fresh) continue;
    ++s.new_genomes;
    std::vector<uint64_t> ticks;
    for (const auto& [robot, t] : g.at) ticks.push_back(t - std::min(t, g.first_tick));
    std::sort(ticks.begin(), ticks.end());
    if (robots > 0 && ticks.size() >= want_half) half.push_back(ticks[want_half - 1]);
    if (robots > 0 && ticks.size() >= robots) all.push_back(ticks[robots - 1]);
  }
  s.reached_half = half.size();
  s.reached_all = all.size();
  s.half_median = quantile(half, 0.5);
  s.half_p90 = quantile(half, 0.9);
  s.all_median = quantile(all, 0.5);
  s.all_p90 = quantile(all, 0.9);
  return s;
}

}  // namespace swarm::inspect
