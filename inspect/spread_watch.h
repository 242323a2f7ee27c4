#pragma once
// How fast a new genome spreads (the `gossip` command). A genome is new
// when its birth is seen: a child's evaluation report (it joins its robot's
// population, and so its robot's gossip, when that evaluation ends). From
// that tick, the ticks until it has reached half, 90% and all of the
// watched robots: a robot has it from the first message that it sent or
// received holding it (its own robot from birth).
//
// The watched robots are those with ids below `receivers` (0: all): the
// inspector may read only the gossip addressed to them, which costs the
// swarm that share of its gossip traffic. The robots a genome reaches are
// not chosen by id, so the times for a share of the watched robots estimate
// the times for that share of the swarm (with 10 watched: the 5th and the
// 9th to get it). Pure: births and messages in, a summary out.

#include <cstdint>
#include <map>
#include <vector>

namespace swarm::inspect {

class SpreadWatch {
 public:
  explicit SpreadWatch(uint32_t receivers = 0) : receivers_(receivers) {}
  void on_birth(uint64_t genome, uint32_t robot, uint64_t tick);
  // One message from `from` to `to` sent at `tick`, holding `genomes`.
  void on_message(uint32_t from, uint32_t to, uint64_t tick, const std::vector<uint64_t>& genomes);

  struct Summary {
    uint32_t watched = 0;       // robots whose receipts count
    uint64_t new_genomes = 0;   // born during the watch and seen in gossip
    uint64_t reached_half = 0, reached_90 = 0, reached_all = 0;
    // Ticks from birth to the watched robot that made half (90%, all) of
    // them: median and 90th percentile over the genomes that got there.
    double half_median = 0, half_p90 = 0, p90_median = 0, p90_p90 = 0, all_median = 0, all_p90 = 0;
  };
  // `robots`: the swarm's size.
  Summary summary(uint32_t robots) const;

 private:
  struct Genome {
    bool born = false;                 // its birth was seen
    uint64_t birth = 0;
    bool gossiped = false;             // seen in a message
    std::map<uint32_t, uint64_t> at;   // watched robot -> tick it had it from
  };
  bool watched(uint32_t robot) const { return receivers_ == 0 || robot < receivers_; }
  void reach(Genome& g, uint32_t robot, uint64_t tick);

  uint32_t receivers_;
  std::map<uint64_t, Genome> genomes_;
};

}  // namespace swarm::inspect
