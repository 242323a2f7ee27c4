#include "robot_node/state_codec.h"

#include <utility>
#include <vector>

namespace swarm::robot {

void save_genome(const GenomeRecord& g, proto::GenomeState* out) {
  out->set_id(g.id);
  out->set_parent_a(g.parent_a);
  out->set_parent_b(g.parent_b);
  out->set_lineage(g.lineage);
  out->mutable_genes()->Assign(g.genes.begin(), g.genes.end());
  out->set_fitness(g.fitness);
  out->set_evaluations(g.evaluations);
}

GenomeRecord load_genome(const proto::GenomeState& in) {
  GenomeRecord g;
  g.id = in.id();
  g.parent_a = in.parent_a();
  g.parent_b = in.parent_b();
  g.lineage = in.lineage();
  g.genes.assign(in.genes().begin(), in.genes().end());
  g.fitness = in.fitness();
  g.evaluations = in.evaluations();
  return g;
}

void save_item(const CacheItem& c, proto::CacheItemState* out) {
  out->set_robot_id(c.robot_id);
  out->set_timestamp(c.timestamp);
  for (const GenomeRecord& g : c.population) save_genome(g, out->add_population());
}

CacheItem load_item(const proto::CacheItemState& in) {
  CacheItem c;
  c.robot_id = in.robot_id();
  c.timestamp = in.timestamp();
  std::vector<GenomeRecord> genomes;
  for (const auto& pg : in.population()) genomes.push_back(load_genome(pg));
  c.population = Population(std::move(genomes));
  return c;
}

void save_message(const GossipMessage& m, proto::GossipMessageState* out) {
  out->set_kind(static_cast<uint32_t>(m.kind));
  out->set_sender(m.sender);
  out->set_destination(m.destination);
  out->set_exchange_id(m.exchange_id);
  out->set_sent_tick(m.sent_tick);
  for (const auto& item : m.items) save_item(item, out->add_items());
}

GossipMessage load_message(const proto::GossipMessageState& in) {
  GossipMessage m;
  m.kind = in.kind() == 1 ? GossipKind::kReply : GossipKind::kRequest;
  m.sender = in.sender();
  m.destination = in.destination();
  m.exchange_id = in.exchange_id();
  m.sent_tick = in.sent_tick();
  for (const auto& pi : in.items()) m.items.push_back(load_item(pi));
  return m;
}

void save_report(const EvaluationReport& r, proto::EvaluationReportState* s) {
  s->set_robot_id(r.robot_id);
  s->set_tick(r.tick);
  s->set_tau(r.tau);
  s->set_fitness(r.fitness);
  s->set_plants(r.plants);
  s->set_is_child(r.is_child);
  s->set_genome_id(r.genome_id);
  s->set_parent_a(r.parent_a);
  s->set_parent_b(r.parent_b);
  s->set_genome_fitness(r.genome_fitness);
  s->set_genome_evaluations(r.genome_evaluations);
  s->set_cache_fill(r.cache_fill);
  s->set_gossip_sent(r.gossip_sent);
  s->set_gossip_received(r.gossip_received);
  s->set_gossip_rejected(r.gossip_rejected);
  s->mutable_cache_peers()->Assign(r.cache_peers.begin(), r.cache_peers.end());
  s->set_cache_age_mean(r.cache_age_mean);
}

EvaluationReport load_report(const proto::EvaluationReportState& s) {
  EvaluationReport r;
  r.robot_id = s.robot_id();
  r.tick = s.tick();
  r.tau = s.tau();
  r.fitness = s.fitness();
  r.plants = s.plants();
  r.is_child = s.is_child();
  r.genome_id = s.genome_id();
  r.parent_a = s.parent_a();
  r.parent_b = s.parent_b();
  r.genome_fitness = s.genome_fitness();
  r.genome_evaluations = s.genome_evaluations();
  r.cache_fill = s.cache_fill();
  r.gossip_sent = s.gossip_sent();
  r.gossip_received = s.gossip_received();
  r.gossip_rejected = s.gossip_rejected();
  r.cache_peers.assign(s.cache_peers().begin(), s.cache_peers().end());
  r.cache_age_mean = s.cache_age_mean();
  return r;
}

}  // namespace swarm::robot
