#pragma once
// Gossip content for the benchmarks: populations of 3 random genomes and a
// newscast request carrying n items plus the sender's own.

#include <cstdint>
#include <vector>

#include "core/gossip.h"
#include "core/rng.h"
#include "robot_node/genome.h"

namespace swarm::bench {

inline std::vector<GenomeRecord> population(uint32_t robot, uint64_t seed) {
  Rng rng(seed, robot);
  std::vector<GenomeRecord> pop;
  for (int i = 0; i < 3; ++i) {
    GenomeRecord g;
    g.id = (uint64_t{robot} << 40) | (i + 1);
    g.genes = robot::random_genes(robot::EvolutionDef{}, rng);
    g.fitness = rng.uniform(0, 50);
    g.evaluations = 1;
    pop.push_back(std::move(g));
  }
  return pop;
}

// A request from `from` carrying `n` items about robots first..first+n-1.
inline GossipMessage request(uint32_t from, uint32_t to, uint32_t first, uint32_t n, uint64_t now) {
  GossipMessage m;
  m.kind = GossipKind::kRequest;
  m.sender = from;
  m.destination = to;
  m.exchange_id = 1;
  m.sent_tick = now;
  for (uint32_t i = 0; i < n; ++i) {
    m.items.push_back(CacheItem{first + i, now - i, population(first + i, 1)});
  }
  m.items.push_back(CacheItem{from, now, population(from, 1)});
  return m;
}

}  // namespace swarm::bench
