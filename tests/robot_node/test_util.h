#pragma once
// Helpers shared by the robot tests: valid genomes, a toy task, overlay checks.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/body_types.h"
#include "core/gossip.h"
#include "core/rng.h"
#include "robot_node/genome.h"
#include "robot_node/robot_def.h"

namespace swarm::robot::testing {

inline GenomeRecord valid_genome(uint64_t id, double fitness, uint64_t seed = 1) {
  Rng rng(seed, id);
  GenomeRecord g;
  g.id = id;
  g.genes = random_genes(EvolutionDef{}, rng);
  g.fitness = fitness;
  g.evaluations = 1;
  return g;
}

inline std::vector<GenomeRecord> valid_population(uint32_t robot, int mu = 3) {
  std::vector<GenomeRecord> pop;
  for (int i = 0; i < mu; ++i) {
    pop.push_back(valid_genome((uint64_t{robot} << 40) | (i + 1), 10.0 * i, robot));
  }
  return pop;
}

inline CacheItem valid_item(uint32_t robot, uint64_t timestamp) {
  return CacheItem{robot, timestamp, valid_population(robot)};
}

// A toy foraging task with no world: the robot is rewarded for driving
// forwards while turning towards the side whose plant ray sees more. The
// chance of "eating a plant" in a tick is a smooth function of the motors,
// so fitness = 100 * plants / tau is a noisy, smooth function of the weights.
class ToyTask {
 public:
  explicit ToyTask(uint64_t seed) : rng_(seed, 77) {}
  Sensors sense() {
    for (float& v : s_) v = static_cast<float>(rng_.uniform());
    return s_;
  }
  // Plants eaten in the step driven by `m` (from the sensors last sensed).
  int eat(const Motor& m, double max_speed = 2.0) {
    const double forward = (m.left + m.right) / (2.0 * max_speed);
    const double turn = (m.left - m.right) / (2.0 * max_speed);
    const double target = 0.8 * (s_[kPlantRayFirst] - s_[kPlantRayFirst + 4]);
    const double q = std::max(0.0, forward) * std::max(0.0, 1.0 - std::fabs(turn - target));
    return rng_.bernoulli(q) ? 1 : 0;
  }

 private:
  Rng rng_;
  Sensors s_{};
};

// Directed overlay: edge u -> v when v's item is in u's cache. Only nodes with
// alive[u] count; edges to dead nodes are ignored.
inline bool strongly_connected(const std::vector<std::vector<uint32_t>>& edges,
                               const std::vector<bool>& alive) {
  const size_t n = edges.size();
  std::vector<std::vector<uint32_t>> rev(n);
  for (size_t u = 0; u < n; ++u) {
    if (!alive[u]) continue;
    for (uint32_t v : edges[u]) {
      if (v < n && alive[v]) rev[v].push_back(static_cast<uint32_t>(u));
    }
  }
  auto reach_all = [&](const std::vector<std::vector<uint32_t>>& g) {
    size_t start = 0;
    while (start < n && !alive[start]) ++start;
    if (start == n) return true;
    std::vector<bool> seen(n, false);
    std::vector<uint32_t> stack{static_cast<uint32_t>(start)};
    seen[start] = true;
    while (!stack.empty()) {
      const uint32_t u = stack.back();
      stack.pop_back();
      for (uint32_t v : g[u]) {
        if (v < n && alive[v] && !seen[v]) {
          seen[v] = true;
          stack.push_back(v);
        }
      }
    }
    for (size_t u = 0; u < n; ++u) {
      if (alive[u] && !seen[u]) return false;
    }
    return true;
  };
  return reach_all(edges) && reach_all(rev);
}

}  // namespace swarm::robot::testing
