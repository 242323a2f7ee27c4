#include "monitor/swarm_metrics.h"

#include "monitor/overlay.h"

#include <algorithm>
#include <numeric>

namespace swarm::monitor {

int tau_bin(uint32_t tau) {
  int bin = 0;
  uint32_t upper = kTauBinBase;
  while (bin < kTauBins - 1 && tau >= upper) {
    ++bin;
    upper *= 2;
  }
  return bin;
}

std::string tau_bin_label(int bin) {
  if (bin == 0) return "lt" + std::to_string(kTauBinBase);
  const uint32_t lo = kTauBinBase << (bin - 1);
  if (bin == kTauBins - 1) return "ge" + std::to_string(lo);
  return std::to_string(lo) + "_" + std::to_string(2 * lo - 1);
}

SwarmMetrics::SwarmMetrics(uint32_t robots, const MetricsDef& def, std::vector<SeasonPhase> phases)
    : robots_(robots),
      def_(def),
      phases_(std::move(phases)),
      last_fitness_(robots, 0.0),
      last_tau_(robots, 0),
      cache_fill_(robots, 0),
      gossip_sent_(robots, 0),
      gossip_received_(robots, 0),
      gossip_rejected_(robots, 0),
      cache_peers_(robots),
      cache_age_(robots, -1.0),
      next_sample_(def.sample_step) {
  if (phases_.empty()) phases_.push_back({0, 1});
}

void SwarmMetrics::integrate_to(uint64_t tick) {
  if (tick <= integral_tick_) return;
  integral_ += (sum_fitness_ / robots_) * static_cast<double>(tick - integral_tick_);
  integral_tick_ = tick;
}

void SwarmMetrics::on_report(const EvaluationReport& r) {
  if (r.robot_id >= robots_) return;  // the transport edge validates; be safe here too
  // Samples due strictly before this report must not see it.
  if (r.tick > 0) advance_to(r.tick - 1);
  integrate_to(r.tick);
  last_fitness_[r.robot_id] = r.fitness;
  last_tau_[r.robot_id] = r.tau;
  cache_fill_[r.robot_id] = r.cache_fill;
  gossip_sent_[r.robot_id] = r.gossip_sent;
  gossip_received_[r.robot_id] = r.gossip_received;
  gossip_rejected_[r.robot_id] = r.gossip_rejected;
  cache_peers_[r.robot_id] = r.cache_peers;
  cache_age_[r.robot_id] = r.cache_age_mean;
  // Exact sum, not a running update, so no rounding drift over long runs.
  sum_fitness_ = std::accumulate(last_fitness_.begin(), last_fitness_.end(), 0.0);
  ++evaluations_;
}

double SwarmMetrics::current_fitness() const { return sum_fitness_ / robots_; }

uint64_t SwarmMetrics::gossip_sent_total() const {
  return std::accumulate(gossip_sent_.begin(), gossip_sent_.end(), uint64_t{0});
}

double SwarmMetrics::current_mean_tau() const {
  uint64_t sum = 0;
  uint32_t n = 0;
  for (uint32_t t : last_tau_) {
    if (t > 0) {
      sum += t;
      ++n;
    }
  }
  return n ? static_cast<double>(sum) / n : 0.0;
}

int SwarmMetrics::season_at(uint64_t tick) const {
  int season = phases_.front().season;
  for (const auto& p : phases_) {
    if (p.start_tick <= tick) season = p.season;
  }
  return season;
}

int SwarmMetrics::advance_to(uint64_t tick) {
  int taken = 0;
  while (next_sample_ <= tick) {
    const uint64_t t = next_sample_;
    integrate_to(t);
    Sample s;
    s.tick = t;
    // The season that produced the interval ending at t.
    s.season = season_at(t - 1);
    s.fitness = current_fitness();
    const uint64_t w = std::min<uint64_t>(def_.window, t);
    double before = 0.0;
    if (t > def_.window) {
      // W is a multiple of the sample step (checked by the config), so T-W is
      // an earlier sample: index (T-W)/step - 1.
      const size_t idx = (t - def_.window) / def_.sample_step - 1;
      before = integral_at_sample_[idx];
    }
    s.fitness_w = (integral_ - before) / static_cast<double>(w);
    s.mean_tau = current_mean_tau();
    for (uint32_t tau : last_tau_) {
      if (tau > 0) ++s.tau_hist[tau_bin(tau)];
    }
    s.plants_per_tick =
        static_cast<double>(status_.plants_eaten_total - last_plants_total_) / def_.sample_step;
    last_plants_total_ = status_.plants_eaten_total;
    s.robots_present = status_.robots_present;
    s.mean_cache_fill =
        static_cast<double>(std::accumulate(cache_fill_.begin(), cache_fill_.end(), uint64_t{0})) /
        robots_;
    s.gossip_sent = std::accumulate(gossip_sent_.begin(), gossip_sent_.end(), uint64_t{0});
    s.gossip_received =
        std::accumulate(gossip_received_.begin(), gossip_received_.end(), uint64_t{0});
    s.gossip_rejected =
        std::accumulate(gossip_rejected_.begin(), gossip_rejected_.end(), uint64_t{0});
    s.evaluations = evaluations_;
    const OverlayStats o = overlay_stats(cache_peers_);
    s.overlay_components = o.components;
    s.overlay_largest = o.largest;
    s.overlay_min_in_degree = o.min_in_degree;
    double age = 0.0;
    uint32_t reported = 0;
    for (double a : cache_age_) {
      if (a >= 0) {
        age += a;
        ++reported;
      }
    }
    s.mean_item_age = reported > 0 ? age / reported : 0.0;
    samples_.push_back(s);
    integral_at_sample_.push_back(integral_);
    next_sample_ += def_.sample_step;
    ++taken;
  }
  return taken;
}

PhaseResult SwarmMetrics::summarise(int season, uint64_t start, uint64_t end,
                                    bool clip_to_window) const {
  PhaseResult r;
  r.season = season;
  r.start_tick = start;
  r.end_tick = end;
  // A sample counts if its window lies inside [start, end]; if the phase is
  // shorter than the window, every sample inside the phase counts.
  const bool long_enough = end - start >= def_.window;
  auto counted = [&](const Sample& s) {
    if (s.tick <= start || s.tick > end) return false;
    return !(clip_to_window && long_enough) || s.tick >= start + def_.window;
  };
  double sum = 0.0;
  int n = 0;
  bool any = false;
  for (const auto& s : samples_) {
    if (!counted(s)) continue;
    r.plateau = any ? std::max(r.plateau, s.fitness_w) : s.fitness_w;
    any = true;
    sum += s.fitness_w;
    ++n;
  }
  if (!any) return r;
  r.mean_fitness_w = sum / n;
  for (const auto& s : samples_) {
    if (counted(s) && s.fitness_w >= def_.convergence_fraction * r.plateau) {
      r.convergence = static_cast<int64_t>(s.tick - start);
      break;
    }
  }
  return r;
}

PhaseResult SwarmMetrics::overall(uint64_t end_tick) const {
  return summarise(phases_.front().season, 0, end_tick, true);
}

std::vector<PhaseResult> SwarmMetrics::per_phase(uint64_t end_tick) const {
  std::vector<PhaseResult> out;
  for (size_t i = 0; i < phases_.size(); ++i) {
    const uint64_t start = phases_[i].start_tick;
    const uint64_t end = i + 1 < phases_.size() ? phases_[i + 1].start_tick : end_tick;
    out.push_back(summarise(phases_[i].season, start, end, true));
  }
  return out;
}

SwarmMetrics::State SwarmMetrics::state() const {
  return State{last_fitness_,   last_tau_,        cache_fill_,        gossip_sent_,
               gossip_received_, gossip_rejected_, cache_peers_,       cache_age_,
               integral_,        integral_tick_,   next_sample_,       last_plants_total_,
               evaluations_,     integral_at_sample_, samples_};
}

void SwarmMetrics::restore(const State& s) {
  last_fitness_ = s.last_fitness;
  last_tau_ = s.last_tau;
  cache_fill_ = s.cache_fill;
  gossip_sent_ = s.gossip_sent;
  gossip_received_ = s.gossip_received;
  gossip_rejected_ = s.gossip_rejected;
  cache_peers_ = s.cache_peers;
  cache_age_ = s.cache_age;
  integral_ = s.integral;
  integral_tick_ = s.integral_tick;
  next_sample_ = s.next_sample;
  last_plants_total_ = s.last_plants_total;
  evaluations_ = s.evaluations;
  integral_at_sample_ = s.integral_at_sample;
  samples_ = s.samples;
  sum_fitness_ = std::accumulate(last_fitness_.begin(), last_fitness_.end(), 0.0);
}

}  // namespace swarm::monitor
