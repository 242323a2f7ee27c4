#pragma once
// Everything a robot's mind can be configured with, defaults in one place
// (DESIGN.md §7, STYLE: one Def struct per thing). The experiment config
// fills these; validate() says what is wrong in words a person can act on.

#include <cstdint>
#include <string>

#include "common/body_types.h"

namespace swarm::robot {

// Controller shape (DESIGN.md §3): 11 sensors + bias -> 3 tanh -> 2 tanh.
inline constexpr int kInputs = kSensorCount + 1;  // last input is the bias, 1
inline constexpr int kHidden = 3;
inline constexpr int kOutputs = 2;
inline constexpr int kWeightCount = kInputs * kHidden + kHidden * kOutputs;  // n = 42
// Genome (DESIGN.md §4): x_1..x_n, sigma_1..sigma_n, x_tau.
inline constexpr int kGeneCount = 2 * kWeightCount + 1;  // 85
inline constexpr int kSigmaFirst = kWeightCount;
inline constexpr int kTauGene = 2 * kWeightCount;

struct EvolutionDef {
  uint32_t mu = 3;                // local population size
  double rho = 0.5;               // probability of re-evaluating instead of making a child
  bool self_adaptive_tau = true;  // false: every evaluation lasts fixed_tau (paper's baselines)
  uint32_t fixed_tau = 256;       // ticks, used when !self_adaptive_tau
  uint32_t tau_min = 50;          // ticks, x_tau = 0
  uint32_t tau_max = 3000;        // ticks, x_tau = 1
  double sigma_floor = 0.001;     // step sizes never go below this
  double x_tau_step = 0.1;        // std dev of the Gaussian step on x_tau
  double max_speed = 2.0;         // wheel speed limit, world units per tick
};

struct NewscastDef {
  uint32_t cache_size = 20;    // c: items kept
  uint32_t period = 100;       // ticks between exchanges a robot starts
  uint32_t reply_timeout = 50; // ticks a request waits for its reply
  // Validation limits for received messages (they are untrusted).
  uint32_t max_robot_id = 1023;       // valid robot ids: 0..max_robot_id (< 2^24)
  uint32_t max_message_items = 64;    // more items than this: message rejected
  uint32_t max_population = 16;       // more genomes in one item: item dropped
  uint64_t future_tolerance = 100;    // ticks a timestamp may be ahead of ours
  uint64_t max_item_age = 3000;       // items older than this leave the cache; 0 = never
  double max_abs_gene = 1e6;          // |gene| above this: item dropped
  double max_fitness = 1e6;           // fitness outside [0, max_fitness]: item dropped
};

struct RobotDef {
  EvolutionDef evolution;
  NewscastDef newscast;
};

// "" when usable, otherwise the first problem found, naming field and value.
std::string validate(const EvolutionDef& def);
std::string validate(const NewscastDef& def);
std::string validate(const RobotDef& def);

}  // namespace swarm::robot
