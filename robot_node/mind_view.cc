#include "robot_node/mind_view.h"

#include <cmath>

namespace swarm::robot {

MindInView mind_of(const Robot& r) {
  MindInView m;
  const GenomeRecord& g = r.current_genome();
  m.tau = r.tau();
  m.evaluation_ticks = r.evaluation_ticks();
  m.evaluation_plants = r.evaluation_plants();
  m.fitness = r.last_fitness();
  // The geometric mean: step sizes multiply under mutation, so their
  // logarithms are what averages.
  double logs = 0;
  int n = 0;
  for (int i = kSigmaFirst; i < kSigmaFirst + kWeightCount && i < static_cast<int>(g.genes.size()); ++i, ++n) {
    logs += std::log(std::max(g.genes[i], 1e-300));
  }
  m.sigma = n > 0 ? std::exp(logs / n) : 0.0;
  m.genome_id = g.id;
  m.lineage = g.lineage != 0 ? g.lineage : g.id;
  return m;
}

}  // namespace swarm::robot
