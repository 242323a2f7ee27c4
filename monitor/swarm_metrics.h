#pragma once
// The paper's performance measures (paper §4, docs/design.md, "Measuring"), computed online
// from evaluation reports and world status, with no knowledge of transport.
//
//   f_i(T)  = fitness of robot i's most recently completed evaluation (0 before any)
//   F(T)    = mean over robots of f_i(T)
//   F_W(T)  = (1/W) * integral_{T-W}^{T} F(t) dt   (exact: F is a step function)
//   plateau = max F_W;  convergence = first T with F_W(T) >= 0.9 * plateau
//
// REQUIRES: reports arrive in non-decreasing tick order, and advance_to(T) is
// called only after every report with tick <= T has been given.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/season.h"
#include "core/messages.h"

namespace swarm::monitor {

struct MetricsDef {
  uint64_t sample_step = 10000;  // docs/design.md, "Defaults for what the paper leaves open" (r)
  uint64_t window = 100000;      // docs/design.md, "Defaults for what the paper leaves open" (r)
  double convergence_fraction = 0.9;
};

// tau histogram bins: octaves [32,64), [64,128), ... [4096, inf), below 32 in bin 0.
inline constexpr int kTauBins = 8;
inline constexpr uint32_t kTauBinBase = 32;
int tau_bin(uint32_t tau);
std::string tau_bin_label(int bin);  // e.g. "64-127"

struct Sample {
  uint64_t tick = 0;
  int season = 1;
  double fitness = 0.0;     // F(T)
  double fitness_w = 0.0;   // F_W(T), window clipped to [0, T] at the start
  double mean_tau = 0.0;    // over robots' latest evaluations (0 before any)
  std::array<uint32_t, kTauBins> tau_hist{};
  double plants_per_tick = 0.0;   // over the last sample step
  uint32_t robots_present = 0;
  double mean_cache_fill = 0.0;
  uint64_t gossip_sent = 0;       // swarm totals, from the latest reports
  uint64_t gossip_received = 0;
  uint64_t gossip_rejected = 0;
  uint64_t evaluations = 0;       // total reports so far
  // The overlay from every robot's latest report (monitor/overlay.h).
  uint32_t overlay_components = 0;
  uint32_t overlay_largest = 0;
  uint32_t overlay_min_in_degree = 0;
  double mean_item_age = 0.0;     // over the robots that have reported, ticks
};

struct PhaseResult {
  int season = 1;
  uint64_t start_tick = 0;
  uint64_t end_tick = 0;
  double plateau = 0.0;
  // Ticks from the phase start to the first F_W >= 0.9 plateau; -1 if no sample.
  int64_t convergence = -1;
  double mean_fitness_w = 0.0;   // mean F_W over the phase's counted samples
};

class SwarmMetrics {
 public:
  SwarmMetrics(uint32_t robots, const MetricsDef& def, std::vector<SeasonPhase> phases);

  void on_report(const EvaluationReport& r);
  void on_status(const WorldStatus& s) { status_ = s; }
  // Takes every sample due at ticks <= `tick`, appending them to samples().
  // Returns how many were taken.
  int advance_to(uint64_t tick);

  const std::vector<Sample>& samples() const { return samples_; }
  uint64_t evaluations() const { return evaluations_; }
  double current_fitness() const;   // F now
  double current_mean_tau() const;
  // Gossip messages sent by the swarm, from each robot's latest report.
  uint64_t gossip_sent_total() const;

  // Plateau and convergence over the whole run (samples with T >= W, or all
  // if the run is shorter), and per season phase: a phase counts only samples
  // whose window lies inside it, so the previous season's fitness does not
  // leak in (all its samples if the phase is shorter than W).
  PhaseResult overall(uint64_t end_tick) const;
  std::vector<PhaseResult> per_phase(uint64_t end_tick) const;

  // Checkpointing: everything needed to continue bit-identically.
  struct State {
    std::vector<double> last_fitness;
    std::vector<uint32_t> last_tau;
    std::vector<uint32_t> cache_fill;
    std::vector<uint64_t> gossip_sent, gossip_received, gossip_rejected;
    std::vector<std::vector<uint32_t>> cache_peers;
    std::vector<double> cache_age;
    double integral = 0.0;
    uint64_t integral_tick = 0;
    uint64_t next_sample = 0;
    uint64_t last_plants_total = 0;
    uint64_t evaluations = 0;
    std::vector<double> integral_at_sample;  // I(T) at each sample, parallel to samples
    std::vector<Sample> samples;
  };
  State state() const;
  void restore(const State& s);

 private:
  int season_at(uint64_t tick) const;
  PhaseResult summarise(int season, uint64_t start, uint64_t end, bool clip_to_window) const;
  void integrate_to(uint64_t tick);

  uint32_t robots_;
  MetricsDef def_;
  std::vector<SeasonPhase> phases_;
  WorldStatus status_;
  std::vector<double> last_fitness_;
  std::vector<uint32_t> last_tau_;
  std::vector<uint32_t> cache_fill_;
  std::vector<uint64_t> gossip_sent_, gossip_received_, gossip_rejected_;
  std::vector<std::vector<uint32_t>> cache_peers_;
  std::vector<double> cache_age_;  // -1: no report yet
  double sum_fitness_ = 0.0;  // recomputed exactly on every report
  double integral_ = 0.0;     // integral of sum_fitness_ dt from 0 to integral_tick_
  uint64_t integral_tick_ = 0;
  uint64_t next_sample_;
  uint64_t last_plants_total_ = 0;
  uint64_t evaluations_ = 0;
  std::vector<double> integral_at_sample_;
  std::vector<Sample> samples_;
};

}  // namespace swarm::monitor
