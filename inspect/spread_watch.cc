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

void SpreadWatch::reach(Genome& g, uint32_t robot, uint64_t tick) {
  if (!watched(robot)) return;
  auto [it, first] = g.at.try_emplace(robot, tick);
  if (!first) it->second = std::min(it->second, tick);
}

void SpreadWatch::on_birth(uint64_t genome, uint32_t robot, uint64_t tick) {
  Genome& g = genomes_[genome];
  g.born = true;
  g.birth = tick;
  reach(g, robot, tick);
}

void SpreadWatch::on_message(uint32_t from, uint32_t to, uint64_t tick, const std::vector<uint64_t>& genomes) {
  for (uint64_t id : genomes) {
    Genome& g = genomes_[id];
    g.gossiped = true;
    // The sender holds it; the receiver has it once the message is in.
    reach(g, from, tick);
    reach(g, to, tick);
  }
}

SpreadWatch::Summary SpreadWatch::summary(uint32_t robots) const {
  Summary s;
  s.watched = receivers_ == 0 ? robots : std::min(receivers_, robots);
  if (s.watched == 0) return s;
  // The k-th robot to have it, for k = half, 90% and all of the watched.
  const size_t k_half = (s.watched + 1) / 2;
  const size_t k_90 = (9 * s.watched + 9) / 10;
  std::vector<uint64_t> half, p90, all;
  for (const auto& [id, g] : genomes_) {
    if (!g.born || !g.gossiped) continue;
    ++s.new_genomes;
    std::vector<uint64_t> ticks;
    for (const auto& [robot, t] : g.at) {
      if (robot < robots) ticks.push_back(t - std::min(t, g.birth));
    }
    std::sort(ticks.begin(), ticks.end());
    if (ticks.size() >= k_half) half.push_back(ticks[k_half - 1]);
    if (ticks.size() >= k_90) p90.push_back(ticks[k_90 - 1]);
    if (ticks.size() >= s.watched) all.push_back(ticks[s.watched - 1]);
  }
  s.reached_half = half.size();
  s.reached_90 = p90.size();
  s.reached_all = all.size();
  s.half_median = quantile(half, 0.5);
  s.half_p90 = quantile(half, 0.9);
  s.p90_median = quantile(p90, 0.5);
  s.p90_p90 = quantile(p90, 0.9);
  s.all_median = quantile(all, 0.5);
  s.all_p90 = quantile(all, 0.9);
  return s;
}

}  // namespace swarm::inspect
