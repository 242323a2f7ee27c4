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
  const GeneSpace space = gene_space(def);
  for (int i = kSigmaFirst; i < kSigmaFirst + kWeightCount; ++i) {
    g[i] = std::clamp(g[i], space.sigma_min, space.sigma_max);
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

double reflect_symmetric(double v, double limit) {
  if (std::fabs(v) <= limit) return v;  // the common case, exact
  return limit * (2.0 * reflect_unit((v + limit) / (2.0 * limit)) - 1.0);
}

void mutate(const EvolutionDef& def, Rng& rng, std::vector<double>& genes) {
  const GeneSpace space = gene_space(def);
  const bool bounded = def.bounds == GeneBounds::kBounded;
  const double e0 = eta0();
  const double e = eta();
  const double common = e0 * rng.normal();  // one draw per genome
  for (int i = 0; i < kWeightCount; ++i) {
    double& sigma = genes[kSigmaFirst + i];
    sigma = std::clamp(sigma * std::exp(common + e * rng.normal()), space.sigma_min,
                       space.sigma_max);
    const double x = genes[i] + sigma * rng.normal();
    genes[i] = bounded ? reflect_symmetric(x, space.weight_max)
                       : std::clamp(x, -space.weight_max, space.weight_max);
  }
  genes[kTauGene] = reflect_unit(genes[kTauGene] + def.x_tau_step * rng.normal());
}

GeneCheck check_genes(const GeneSpace& space, double max_fitness,
                      const std::vector<double>& genes, double fitness) {
  if (genes.size() != static_cast<size_t>(kGeneCount)) return GeneCheck::kWrongGeneCount;
  // Branch-free so it vectorises: every comparison is false for NaN, so
  // NaN fails here too; only a failure is classified.
  bool ok = fitness >= 0.0 && fitness <= max_fitness;
  for (int i = 0; i < kWeightCount; ++i) ok &= std::fabs(genes[i]) <= space.weight_max;
  for (int i = kSigmaFirst; i < kSigmaFirst + kWeightCount; ++i) {
    ok &= genes[i] >= space.sigma_min && genes[i] <= space.sigma_max;
  }
  ok &= genes[kTauGene] >= 0.0 && genes[kTauGene] <= 1.0;
  if (ok) return GeneCheck::kGenesOk;
  bool finite = std::isfinite(fitness);
  for (double v : genes) finite &= std::isfinite(v);
  return finite ? GeneCheck::kOutOfRange : GeneCheck::kNonFinite;
}

const char* to_string(GeneCheck c) {
  switch (c) {
    case GeneCheck::kGenesOk: return "ok";
    case GeneCheck::kWrongGeneCount: return "wrong gene count";
    case GeneCheck::kNonFinite: return "non-finite gene or fitness";
    case GeneCheck::kOutOfRange: return "gene or fitness outside the experiment's gene space";
  }
  return "?";
}

}  // namespace swarm::robot
