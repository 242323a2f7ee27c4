#pragma once
// Everything a robot's mind can be configured with, defaults in one place
// (docs/design.md, "Defaults for what the paper leaves open": one Def struct per thing). The experiment config
// fills these; validate() says what is wrong in words a person can act on.

#include <cstdint>
#include <string>

#include "core/body_def.h"
#include "core/body_types.h"
#include "core/def_error.h"
#include "core/gossip.h"

namespace swarm::robot {

// Controller shape (docs/design.md, "The robot and the world"): 11 sensors + bias -> 3 tanh -> 2 tanh.
inline constexpr int kInputs = kSensorCount + 1;  // last input is the bias, 1
inline constexpr int kHidden = 3;
inline constexpr int kOutputs = 2;
inline constexpr int kWeightCount = kInputs * kHidden + kHidden * kOutputs;  // n = 42
// Genome (docs/design.md, "Evolution"): x_1..x_n, sigma_1..sigma_n, x_tau.
inline constexpr int kGeneCount = 2 * kWeightCount + 1;  // 85
inline constexpr int kSigmaFirst = kWeightCount;
inline constexpr int kTauGene = 2 * kWeightCount;

// How far genes may go (docs/robot.md, "Gene space"). The paper (§3.3) names
// no bounds; its authors' roborobo controllers floor sigma and nothing else.
enum class GeneBounds : uint8_t {
  // Paper-faithful: sigma >= sigma_floor, weights unbounded. Genes are still
  // kept within +-kGeneNumericLimit so that arithmetic never overflows.
  kFloorOnly,
  // sigma clamped to [sigma_floor, sigma_max]; weights reflected into
  // [-weight_max, weight_max] (reflection, unlike clamping, piles no mass on
  // the bounds).
  kBounded,
};
const char* to_string(GeneBounds b);

// The bound floor-only mode keeps so that arithmetic stays finite: the
// controller computes in float (max 3.4e38), and 12 inputs in [0,1] times
// weights of 1e30 cannot overflow it. A lineage gets there only after
// log(sigma) has random-walked past 69, long after tanh saturated.
inline constexpr double kGeneNumericLimit = 1e30;

struct EvolutionDef {
  uint32_t mu = 3;                // local population size
  double rho = 0.5;               // probability of re-evaluating instead of making a child
  bool self_adaptive_tau = true;  // false: every evaluation lasts fixed_tau (paper's baselines)
  uint32_t fixed_tau = 256;       // ticks, used when !self_adaptive_tau
  uint32_t tau_min = 50;          // ticks, x_tau = 0
  uint32_t tau_max = 3000;        // ticks, x_tau = 1
  double sigma_floor = 0.001;     // step sizes never go below this
  GeneBounds bounds = GeneBounds::kBounded;
  double sigma_max = 1.0;         // kBounded: step sizes never go above this
  double weight_max = 10.0;       // kBounded: |weight| never goes above this
  double x_tau_step = 0.1;        // std dev of the Gaussian step on x_tau
};

struct NewscastDef {
  uint32_t cache_size = kDefaultCacheSize;  // c: items kept
  uint32_t period = 100;       // ticks between exchanges a robot starts
  uint32_t reply_timeout = 50; // ticks a request waits for its reply
  // With a full cache, contact a seed peer with this probability (0:
  // newscast as specified; docs/robustness.md, "A long partition").
  double seed_contact = 0.0;
  // Validation limits for received messages (they are untrusted).
  uint32_t max_robot_id = 1023;       // valid robot ids: 0..max_robot_id (< 2^24)
  uint32_t max_message_items = 64;    // more items than this: message rejected
  uint32_t max_population = 16;       // more genomes in one item: item dropped
  uint64_t future_tolerance = 100;    // ticks a timestamp may be ahead of ours
  uint64_t max_item_age = 3000;       // items older than this leave the cache; 0 = never
  // fitness outside [0, max_fitness]: item dropped. The experiment sets it
  // from the world (100 x plants, the most a robot can eat in one tick);
  // gene limits come from the EvolutionDef (GeneSpace).
  double max_fitness = 1e6;
};

// The set of genes that evolution under an EvolutionDef can produce: the
// limits every receiver checks, so that an honest genome is never rejected
// (docs/design.md, "Wire checks", validation agrees with evolution).
struct GeneSpace {
  double weight_max = kGeneNumericLimit;  // |x_i| <= weight_max
  double sigma_min = 0.001;               // sigma_i in [sigma_min, sigma_max]
  double sigma_max = kGeneNumericLimit;
  // x_tau is always in [0, 1].
};
GeneSpace gene_space(const EvolutionDef& def);

struct RobotDef {
  BodyDef body;  // the controller drives it within body.max_speed
  EvolutionDef evolution;
  NewscastDef newscast;
};

// Ok when usable, otherwise the first problem found, naming field and value.
DefError validate(const EvolutionDef& def);
DefError validate(const NewscastDef& def);
DefError validate(const RobotDef& def);

}  // namespace swarm::robot
