#pragma once
// How far a genome's lineage spreads through the swarm (docs/robustness.md,
// "Spread"), read from a run's evaluations: a founder reaches a robot when
// a child with the founder among its ancestors is evaluated there (parents
// come from the robot's own population or from genomes that gossip brought,
// so a lineage crosses robots only through gossip). Founders: the first
// child evaluated at or after each multiple of `every_ticks`. For each, the
// ticks from its evaluation to its lineage's first evaluation on 50% and on
// 90% of the robots. Reads child rows (output evaluations "children" or
// "all"); re-evaluations are skipped.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace swarm::report {

struct SpreadFounder {
  uint64_t genome_id = 0;
  uint32_t robot = 0;
  uint64_t tick = 0;                  // its evaluation's end
  uint32_t reached = 1;               // robots its lineage reached (its own included)
  static constexpr uint64_t kNever = UINT64_MAX;
  uint64_t to_half = kNever;          // ticks from `tick` to 50% of the robots
  uint64_t to_90 = kNever;            // ... to 90%
};

// `robots`: the swarm's size (0: the largest robot id in the file + 1).
// "" on success, else "<file>:<line>: <why>". A malformed last line (a run
// still writing, or killed mid-row) is ignored.
std::string genome_spread(const std::function<bool(std::string&)>& next_line, const std::string& file,
                          uint32_t robots, uint64_t every_ticks, std::vector<SpreadFounder>* out);

// Per bin of `bin_ticks` by the founders' ticks: founders, the share that
// reached 50% and 90% of the robots, and the median and largest ticks to
// each among those that did. A markdown table.
std::string spread_table(const std::vector<SpreadFounder>& founders, uint64_t bin_ticks);

}  // namespace swarm::report
