#pragma once
// Selection on tau, read from a run's evaluations (docs/results.md, "Why tau
// drifts"), in its two stages:
//  - tournaments: are the parents they pick shorter- or longer-lived than
//    the pool they were picked from? The pool of a bin is every genome
//    re-evaluated in it, counted once: re-evaluation draws only from local
//    populations, and tournaments draw from local and cached populations.
//  - replacement: are the children that enter a population (a child that
//    is ever re-evaluated did) shorter-lived than all the children made?
// Each child row names its parents; a genome's tau is the one of its first
// row (a genome keeps its tau). Needs every evaluation row (output mode
// "all"): re-evaluations are the pool.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace swarm::report {

struct TauSelectionBin {
  uint64_t start_tick = 0;  // [start_tick, end_tick)
  uint64_t end_tick = 0;
  uint64_t children = 0;       // children made (evaluated) in the bin
  uint64_t accepted = 0;       // of those, the ones that entered a population
  uint64_t pool_genomes = 0;   // distinct genomes re-evaluated in the bin
  // Means of log2(tau), reported as geometric means in ticks.
  double pool_tau = 0.0;      // over the pool
  double parent_tau = 0.0;    // over both parents of every child made in the bin
  double child_tau = 0.0;     // over the children (after mutation of x_tau)
  double accepted_tau = 0.0;  // over the accepted children
  // In octaves (log2); < 0 means that stage favours short evaluations.
  double tournament_octaves = 0.0;   // parents - pool
  double replacement_octaves = 0.0;  // accepted children - children
};

// Reads evaluations.csv lines from `next_line` (returns false at the end)
// and fills `out` with bins of `bin_ticks`. "" on success, else
// "<file>:<line>: <why>". A malformed last line (a run still writing, or
// killed mid-row) is ignored.
std::string tau_selection(const std::function<bool(std::string&)>& next_line,
                          const std::string& file, uint64_t bin_ticks,
                          std::vector<TauSelectionBin>* out);

// A markdown table of the bins.
std::string tau_selection_table(const std::vector<TauSelectionBin>& bins);

}  // namespace swarm::report
