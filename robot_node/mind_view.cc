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
  // logarithms are what averages. A product, taken back into a logarithm
  // before it could leave a double's range: two logs a genome instead of 42
  // (a view of the one-process run every 100 ticks spent 4% of the run in them).
  double logs = 0, product = 1;
  int n = 0;
  for (int i = kSigmaFirst; i < kSigmaFirst + kWeightCount && i < static_cast<int>(g.genes.size()); ++i, ++n) {
    product *= std::max(g.genes[i], 1e-300);
    if (product < 1e-200 || product > 1e200) {
      logs += std::log(product);
      product = 1;
    }
  }
  m.sigma = n > 0 ? std::exp((logs + std::log(product)) / n) : 0.0;
  m.genome_id = g.id;
  m.lineage = g.lineage != 0 ? g.lineage : g.id;
  return m;
}

}  // namespace swarm::robot
