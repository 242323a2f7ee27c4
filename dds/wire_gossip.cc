#include "dds/wire_gossip.h"

#include <utility>

#include "dds/wire_sequence.h"

namespace swarm::dds {

void to_wire(const GossipMessage& m, WireGossip* out) {
  size_t genomes = 0;
  for (const auto& it : m.items) genomes += it.population.size();
  out->items.assign(m.items.size(), swarm_dds_CacheItem{});
  out->genomes.assign(genomes, swarm_dds_Genome{});
  size_t g = 0;
  for (size_t i = 0; i < m.items.size(); ++i) {
    const CacheItem& it = m.items[i];
    swarm_dds_CacheItem& w = out->items[i];
    w.robot_id = it.robot_id;
    w.timestamp = it.timestamp;
    w.population._buffer = out->genomes.data() + g;
    w.population._length = w.population._maximum = static_cast<uint32_t>(it.population.size());
    w.population._release = false;
    for (const GenomeRecord& r : it.population) {
      swarm_dds_Genome& wg = out->genomes[g++];
      wg.id = r.id;
      wg.parent_a = r.parent_a;
      wg.parent_b = r.parent_b;
      wg.lineage = r.lineage;
      // Pointing at our genes avoids a copy (dds_write serialises before
      // returning).
      detail::borrow(wg.genes, r.genes);
      wg.fitness = r.fitness;
      wg.evaluations = r.evaluations;
    }
  }
  out->msg.kind = static_cast<uint8_t>(m.kind);
  out->msg.sender = m.sender;
  out->msg.destination = m.destination;
  out->msg.exchange_id = m.exchange_id;
  out->msg.sent_tick = m.sent_tick;
  detail::point(out->msg.items, out->items);
}

std::string from_wire(const swarm_dds_Gossip& in, const GossipLimits& lim, GossipMessage* out) {
  if (in.kind > 1) return "gossip kind " + std::to_string(in.kind);
  if (in.sender >= lim.robots || in.destination >= lim.robots) {
    return "gossip from robot " + std::to_string(in.sender) + " to robot " + std::to_string(in.destination) +
           " in a swarm of " + std::to_string(lim.robots);
  }
  if (in.items._length > lim.max_items) {
    return "gossip with " + std::to_string(in.items._length) + " items (limit " +
           std::to_string(lim.max_items) + ")";
  }
  out->kind = in.kind == 0 ? GossipKind::kRequest : GossipKind::kReply;
  out->sender = in.sender;
  out->destination = in.destination;
  out->exchange_id = in.exchange_id;
  out->sent_tick = in.sent_tick;
  out->items.clear();
  out->items.reserve(in.items._length);
  for (uint32_t i = 0; i < in.items._length; ++i) {
    const swarm_dds_CacheItem& w = in.items._buffer[i];
    if (w.population._length > lim.max_population) return "gossip item population too large";
    std::vector<GenomeRecord> pop;
    pop.reserve(w.population._length);
    for (uint32_t k = 0; k < w.population._length; ++k) {
      const swarm_dds_Genome& wg = w.population._buffer[k];
      if (wg.genes._length > lim.max_genes) return "gossip genome with too many genes";
      GenomeRecord r;
      r.id = wg.id;
      r.parent_a = wg.parent_a;
      r.parent_b = wg.parent_b;
      r.lineage = wg.lineage;
      r.genes.assign(wg.genes._buffer, wg.genes._buffer + wg.genes._length);
      r.fitness = wg.fitness;
      r.evaluations = wg.evaluations;
      pop.push_back(std::move(r));
    }
    out->items.push_back(CacheItem{w.robot_id, w.timestamp, Population(std::move(pop))});
  }
  return "";
}

}  // namespace swarm::dds
