#pragma once
// Genome operators (paper §3.3-3.4, docs/design.md, "Evolution"). A genome is a
// swarm::GenomeRecord whose genes are x_1..x_n, sigma_1..sigma_n, x_tau
// (n = kWeightCount = 42). These functions are pure apart from the Rng.

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/gossip.h"
#include "core/rng.h"
#include "robot_node/robot_def.h"

namespace swarm::robot {

// Learning rates of Schwefel's self-adaptation with n step sizes. Named eta,
// never tau: tau is the evaluation time.
inline double eta0() { return 1.0 / std::sqrt(2.0 * kWeightCount); }
inline double eta() { return 1.0 / std::sqrt(2.0 * std::sqrt(static_cast<double>(kWeightCount))); }

// paper §3.4: tau = exp(alpha * x_tau + beta), alpha = ln tau_max - ln tau_min,
// beta = ln tau_min, so with x_tau ~ U[0,1], p(tau) = 1/(alpha tau).
// Rounded to whole ticks and clamped to [tau_min, tau_max]; x_tau outside
// [0,1] is clamped first. Fixed-tau mode returns def.fixed_tau.
uint32_t tau_of(const EvolutionDef& def, double x_tau);

// All 2n+1 genes U[0,1]; step sizes raised to the floor (paper §3.3).
std::vector<double> random_genes(const EvolutionDef& def, Rng& rng);

// Averaging crossover over all genes: child_i = (a_i + b_i) / 2.
// REQUIRES: a.size() == b.size() == kGeneCount.
void average_crossover(const std::vector<double>& a, const std::vector<double>& b,
                       std::vector<double>& child);

// In place: sigma_i' = sigma_i * exp(eta0*N(0,1) + eta*N_i(0,1)) clamped to
// [sigma_min, sigma_max], x_i' = x_i + sigma_i' * N_i(0,1) reflected into
// [-weight_max, weight_max] (the gene space of def; floor-only mode clamps
// weights at the numeric limit instead, so it stays the paper's arithmetic);
// x_tau' = x_tau + x_tau_step*N(0,1) reflected into [0,1].
// REQUIRES: genes.size() == kGeneCount.
void mutate(const EvolutionDef& def, Rng& rng, std::vector<double>& genes);

// Folds v into [0,1] by reflection at both ends (keeps a uniform x_tau
// uniform, unlike clamping, which would pile mass on tau_min and tau_max).
double reflect_unit(double v);
// Folds v into [-limit, limit] the same way. REQUIRES: limit > 0.
double reflect_symmetric(double v, double limit);

// Why `genes` (and a fitness) cannot have come from evolution in `space`
// with fitness limit max_fitness, or kGenesOk. Every gene finite; |x_i| <=
// weight_max; sigma_i in [sigma_min, sigma_max]; x_tau in [0,1]; fitness in
// [0, max_fitness]. Newscast and checkpoint restore both use this, so the
// swarm never refuses a genome it could have made itself.
enum class GeneCheck : uint8_t { kGenesOk, kWrongGeneCount, kNonFinite, kOutOfRange };
GeneCheck check_genes(const GeneSpace& space, double max_fitness,
                      const std::vector<double>& genes, double fitness);
const char* to_string(GeneCheck c);

}  // namespace swarm::robot
