#pragma once
// How fast a new genome spreads, as the radio's traffic shows it (the
// `gossip` command): a genome is new when its id first appears in a gossip
// message after a warm-up (every robot's population travels in every
// exchange, so by then every genome already alive has been seen); from the
// tick of that message, the ticks until messages carrying it have reached
// half of the robots, and all of them. Pure: messages in, a summary out.

#include <cstdint>
#include <map>
#include <set>
#include <vector>

namespace swarm::inspect {

class SpreadWatch {
 public:
  // `warmup_s`: seconds of watching before a first sighting counts as new.
  explicit SpreadWatch(double warmup_s) : warmup_(warmup_s) {}
  // One message from `from` to `to` sent at `tick`, holding `genomes`
  // (their ids), seen at `t_s` into the watch.
  void on_message(uint32_t from, uint32_t to, uint64_t tick, const std::vector<uint64_t>& genomes,
                  double t_s);

  struct Summary {
    uint64_t new_genomes = 0;
    uint64_t reached_half = 0, reached_all = 0;
    // Ticks from a new genome's first message to the message that brought
    // it to the robot making half (all) of `robots`: median and 90th
    // percentile over the genomes that got there.
    double half_median = 0, half_p90 = 0, all_median = 0, all_p90 = 0;
  };
  Summary summary(uint32_t robots) const;

 private:
  struct Genome {
    bool fresh = false;                // first seen after the warm-up
    uint64_t first_tick = 0;
    std::map<uint32_t, uint64_t> at;   // robot -> tick it was first sent to (or from) it
  };
  double warmup_;
  std::map<uint64_t, Genome> genomes_;
};

}  // namespace swarm::inspect
