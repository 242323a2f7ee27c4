#include "robot_node/genome.h"

#include <algorithm>
#include <cmath>

namespace swarm::robot {

uint32_t tau_of(const EvolutionDef& def, double x_tau) {
  if (!def.self_adaptive_tau) return def.fixed_tau;
  if (!(x_tau >= 0.0)) x_tau = 0.0;  // also catches NaN
  if (x_tau > 1.0) x_tau = 1.0;
  const double lo = std::log(static_cast<double>(def.tau_min));
  const double alpha = std::log(static_cast<double>(def.tau_max)) - lo;
  const double t = std::round(std::exp(alpha * x_tau + lo));
  return std::clamp(static_cast<uint32_t>(t), def.tau_min, def.tau_max);
}

std::vector<double> random_genes(const EvolutionDef& def, Rng& rng) {
  std::vector<double> g(kGeneCount);
  for (double& v : g) v = rng.uniform();
  for (int i = kSigmaFirst; i < kSigmaFirst + kWeightCount; ++i) {
    g[i] = std::max(g[i], def.sigma_floor);
  }
  return g;
}

void average_crossover(const std::vector<double>& a, const std::vector<double>& b,
                       std::vector<double>& child) {
  child.resize(a.size());
  for (size_t i = 0; i < a.size(); ++i) child[i] = 0.5 * (a[i] + b[i]);
}

double reflect_unit(double v) {
  if (!std::isfinite(v)) return 0.5;
  v = std::fmod(std::fabs(v), 2.0);  // period 2, now in [0, 2)
  return v > 1.0 ? 2.0 - v : v;
}

void mutate(const EvolutionDef& def, Rng& rng, std::vector<double>& genes) {
  const double e0 = eta0();
  const double e = eta();
  const double common = e0 * rng.normal();  // one draw per genome
  for (int i = 0; i < kWeightCount; ++i) {
    double& sigma = genes[kSigmaFirst + i];
    sigma = std::max(def.sigma_floor, sigma * std::exp(common + e * rng.normal()));
    genes[i] += sigma * rng.normal();
  }
  genes[kTauGene] = reflect_unit(genes[kTauGene] + def.x_tau_step * rng.normal());
}

}  // namespace swarm::robot
