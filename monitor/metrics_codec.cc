#include "monitor/metrics_codec.h"

#include <algorithm>

namespace swarm::monitor {

void save_metrics(const SwarmMetrics::State& s, proto::MonitorState* out) {
  out->mutable_last_fitness()->Assign(s.last_fitness.begin(), s.last_fitness.end());
  out->mutable_last_tau()->Assign(s.last_tau.begin(), s.last_tau.end());
  out->mutable_cache_fill()->Assign(s.cache_fill.begin(), s.cache_fill.end());
  out->mutable_gossip_sent()->Assign(s.gossip_sent.begin(), s.gossip_sent.end());
  out->mutable_gossip_received()->Assign(s.gossip_received.begin(), s.gossip_received.end());
  out->mutable_gossip_rejected()->Assign(s.gossip_rejected.begin(), s.gossip_rejected.end());
  for (const auto& peers : s.cache_peers) {
    out->add_cache_peers()->mutable_ids()->Assign(peers.begin(), peers.end());
  }
  out->mutable_cache_age()->Assign(s.cache_age.begin(), s.cache_age.end());
  out->set_integral(s.integral);
  out->set_integral_tick(s.integral_tick);
  out->set_next_sample(s.next_sample);
  out->set_last_plants_total(s.last_plants_total);
  out->set_evaluations(s.evaluations);
  for (size_t i = 0; i < s.samples.size(); ++i) {
    const auto& x = s.samples[i];
    auto* p = out->add_samples();
    p->set_tick(x.tick);
    p->set_season(x.season);
    p->set_fitness(x.fitness);
    p->set_fitness_w(x.fitness_w);
    p->set_mean_tau(x.mean_tau);
    p->mutable_tau_hist()->Assign(x.tau_hist.begin(), x.tau_hist.end());
    p->set_plants_per_tick(x.plants_per_tick);
    p->set_robots_present(x.robots_present);
    p->set_mean_cache_fill(x.mean_cache_fill);
    p->set_gossip_sent(x.gossip_sent);
    p->set_gossip_received(x.gossip_received);
    p->set_gossip_rejected(x.gossip_rejected);
    p->set_evaluations(x.evaluations);
    p->set_integral(s.integral_at_sample[i]);
    p->set_overlay_components(x.overlay_components);
    p->set_overlay_largest(x.overlay_largest);
    p->set_overlay_min_in_degree(x.overlay_min_in_degree);
    p->set_mean_item_age(x.mean_item_age);
  }
}

std::string load_metrics(const proto::MonitorState& in, size_t robots,
                         SwarmMetrics::State* s) {
  if (static_cast<size_t>(in.last_fitness_size()) != robots ||
      static_cast<size_t>(in.last_tau_size()) != robots ||
      static_cast<size_t>(in.cache_fill_size()) != robots ||
      static_cast<size_t>(in.gossip_sent_size()) != robots ||
      static_cast<size_t>(in.gossip_received_size()) != robots ||
      static_cast<size_t>(in.gossip_rejected_size()) != robots) {
    return "monitor state is for another robot count";
  }
  s->last_fitness.assign(in.last_fitness().begin(), in.last_fitness().end());
  s->last_tau.assign(in.last_tau().begin(), in.last_tau().end());
  s->cache_fill.assign(in.cache_fill().begin(), in.cache_fill().end());
  s->gossip_sent.assign(in.gossip_sent().begin(), in.gossip_sent().end());
  s->gossip_received.assign(in.gossip_received().begin(), in.gossip_received().end());
  s->gossip_rejected.assign(in.gossip_rejected().begin(), in.gossip_rejected().end());
  // Older checkpoints have no overlay: it fills in from the next reports.
  s->cache_peers.assign(robots, {});
  s->cache_age.assign(robots, -1.0);
  if (in.cache_peers_size() != 0 || in.cache_age_size() != 0) {
    if (static_cast<size_t>(in.cache_peers_size()) != robots ||
        static_cast<size_t>(in.cache_age_size()) != robots) {
      return "monitor state's overlay is for another robot count";
    }
    for (size_t i = 0; i < robots; ++i) {
      const auto& ids = in.cache_peers(static_cast<int>(i)).ids();
      s->cache_peers[i].assign(ids.begin(), ids.end());
      s->cache_age[i] = in.cache_age(static_cast<int>(i));
    }
  }
  s->integral = in.integral();
  s->integral_tick = in.integral_tick();
  s->next_sample = in.next_sample();
  s->last_plants_total = in.last_plants_total();
  s->evaluations = in.evaluations();
  s->samples.clear();
  s->integral_at_sample.clear();
  for (const auto& p : in.samples()) {
    Sample x;
    x.tick = p.tick();
    x.season = p.season();
    x.fitness = p.fitness();
    x.fitness_w = p.fitness_w();
    x.mean_tau = p.mean_tau();
    if (p.tau_hist_size() != kTauBins) return "monitor sample has a bad histogram";
    std::copy(p.tau_hist().begin(), p.tau_hist().end(), x.tau_hist.begin());
    x.plants_per_tick = p.plants_per_tick();
    x.robots_present = p.robots_present();
    x.mean_cache_fill = p.mean_cache_fill();
    x.gossip_sent = p.gossip_sent();
    x.gossip_received = p.gossip_received();
    x.gossip_rejected = p.gossip_rejected();
    x.evaluations = p.evaluations();
    x.overlay_components = p.overlay_components();
    x.overlay_largest = p.overlay_largest();
    x.overlay_min_in_degree = p.overlay_min_in_degree();
    x.mean_item_age = p.mean_item_age();
    s->samples.push_back(x);
    s->integral_at_sample.push_back(p.integral());
  }
  return "";
}

}  // namespace swarm::monitor
