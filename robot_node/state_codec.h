#pragma once
// GenomeRecord <-> proto::GenomeState, shared by the robot's and newscast's
// save/restore and by the one-process runner's checkpoint of gossip in flight.

#include "common/gossip.h"
#include "robot_state.pb.h"

namespace swarm::robot {

inline void save_genome(const GenomeRecord& g, proto::GenomeState* out) {
  out->set_id(g.id);
  out->set_parent_a(g.parent_a);
  out->set_parent_b(g.parent_b);
  out->mutable_genes()->Assign(g.genes.begin(), g.genes.end());
  out->set_fitness(g.fitness);
  out->set_evaluations(g.evaluations);
}

inline GenomeRecord load_genome(const proto::GenomeState& in) {
  GenomeRecord g;
  g.id = in.id();
  g.parent_a = in.parent_a();
  g.parent_b = in.parent_b();
  g.genes.assign(in.genes().begin(), in.genes().end());
  g.fitness = in.fitness();
  g.evaluations = in.evaluations();
  return g;
}

}  // namespace swarm::robot
