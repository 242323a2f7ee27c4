#include "dds/wire_report.h"

#include <cmath>

#include "dds/wire_sequence.h"

namespace swarm::dds {

void to_wire(const EvaluationReport& r, swarm_dds_EvaluationReport* out) {
  out->robot_id = r.robot_id;
  out->tick = r.tick;
  out->tau = r.tau;
  out->fitness = r.fitness;
  out->plants = r.plants;
  out->is_child = r.is_child;
  out->genome_id = r.genome_id;
  out->parent_a = r.parent_a;
  out->parent_b = r.parent_b;
  out->genome_fitness = r.genome_fitness;
  out->genome_evaluations = r.genome_evaluations;
  out->cache_fill = r.cache_fill;
  out->gossip_sent = r.gossip_sent;
  out->gossip_received = r.gossip_received;
  out->gossip_rejected = r.gossip_rejected;
  detail::borrow(out->cache_peers, r.cache_peers);
  out->cache_age_mean = r.cache_age_mean;
}

std::string from_wire(const swarm_dds_EvaluationReport& in, uint32_t robots,
                      EvaluationReport* out) {
  if (in.robot_id >= robots) return "report from unknown robot " + std::to_string(in.robot_id);
  if (!std::isfinite(in.fitness) || in.fitness < 0 || !std::isfinite(in.genome_fitness)) {
    return "report fitness is not a finite non-negative number";
  }
  if (in.tau == 0) return "report with tau 0";
  if (in.cache_peers._length > robots) return "report with more cache peers than robots";
  for (uint32_t k = 0; k < in.cache_peers._length; ++k) {
    if (in.cache_peers._buffer[k] >= robots) return "report names an unknown cache peer";
  }
  if (!std::isfinite(in.cache_age_mean) || in.cache_age_mean < 0) {
    return "report cache age is not a finite non-negative number";
  }
  out->robot_id = in.robot_id;
  out->tick = in.tick;
  out->tau = in.tau;
  out->fitness = in.fitness;
  out->plants = in.plants;
  out->is_child = in.is_child;
  out->genome_id = in.genome_id;
  out->parent_a = in.parent_a;
  out->parent_b = in.parent_b;
  out->genome_fitness = in.genome_fitness;
  out->genome_evaluations = in.genome_evaluations;
  out->cache_fill = in.cache_fill;
  out->gossip_sent = in.gossip_sent;
  out->gossip_received = in.gossip_received;
  out->gossip_rejected = in.gossip_rejected;
  out->cache_peers.assign(in.cache_peers._buffer, in.cache_peers._buffer + in.cache_peers._length);
  out->cache_age_mean = in.cache_age_mean;
  return "";
}

}  // namespace swarm::dds
