#pragma once
// A run's genealogy in the ALife phylogeny data standard
// (https://alife-data-standards.github.io/alife-data-standards/phylogeny.html;
// docs/tools.md, "Phylogeny"), from its evaluations.csv: one CSV row per
// genome, columns id, ancestor_list, origin_time, destruction_time, robot,
// tau, fitness.
//
// What the file says about a genome (robot_node/robot.h, robot.cc):
//  - ids are (robot << 40) | serial, the serial counting from 1 per robot;
//    a robot's first mu serials are its initial random genomes, made before
//    its first tick, with no parents (parent_a = parent_b = 0);
//  - a child row (is_child 1) is a child's first evaluation, made by the
//    robot of that row from two tournament winners parent_a and parent_b
//    (the same genome twice if both tournaments picked it); `tick` is the
//    tick the evaluation ended, and it began, the child just made, tau
//    ticks before (evaluations follow each other without a gap);
//  - with the default output (children), initial genomes have no rows and
//    appear only as parents; with "all", their first evaluation is a row
//    with is_child 0 and no parents.
//
// Rows:
//  - a child: ancestor_list its parents ([a] if both are a), origin_time
//    tick - tau, robot, tau and fitness of its child row;
//  - a root: every initial genome the file names, and every one of
//    robots x mu when the run's size is known: ancestor_list [none],
//    origin_time 0, tau and fitness of its first evaluation if the file
//    holds it (output "all"), else empty;
//  - a parent that has no child row and is no initial genome (rows lost:
//    a monitor that dropped reports, a file cut at its start): its own
//    ancestors are unknown, so ancestor_list [none] (the standard's list
//    holds the ancestors that are in the file) and origin_time, tau and
//    fitness empty, which tells it from a root. counts().unknown says how
//    many.
// destruction_time is always empty: a genome leaves its robot's population
// when a better child replaces it, but copies live on in other robots'
// newscast caches, and can still be picked as parents, until they age out,
// and none of that is in the file.

#include <cstdint>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "report/evaluation_rows.h"

namespace swarm::report {

struct PhylogenyCounts {
  uint64_t roots = 0;
  uint64_t children = 0;
  uint64_t unknown = 0;  // parents with no row of their own that are no initial genomes
  uint64_t rows() const { return roots + children + unknown; }
};

// The robot and the serial in a genome id (robot_node/robot.h, next_genome_id()).
inline constexpr int kGenomeSerialBits = 40;
inline uint64_t robot_of_genome(uint64_t id) { return id >> kGenomeSerialBits; }

class Phylogeny {
 public:
  // `mu`: initial genomes per robot; `robots`: the swarm's size, 0 if
  // unknown (then the roots are the initial genomes the file names).
  Phylogeny(uint32_t mu, uint32_t robots) : mu_(mu), robots_(robots) {}

  // Reads the file a first time: which genomes get a row. "" or
  // "<file>:<line>: <why>", or "<file>: <why>" for a genome with two child
  // rows. A cut last row is ignored, as by the other commands.
  std::string scan(const NextLine& next_line, const std::string& file);
  // Reads the same file again, up to the last row scan() took, and writes
  // the CSV on `out`: the header, the roots, the parents without a row,
  // then the children in the file's order (tick order: ancestors first).
  // "" or why not.
  std::string write(const NextLine& next_line, const std::string& file, std::ostream& out) const;

  const PhylogenyCounts& counts() const { return counts_; }
  // The parents without a row, ascending.
  const std::vector<uint64_t>& unknown() const { return unknown_; }

  static constexpr const char* kHeader = "id,ancestor_list,origin_time,destruction_time,robot,tau,fitness\n";

 private:
  struct Root {
    bool evaluated = false;  // the file holds its first evaluation
    uint64_t tick = 0, tau = 0;
    std::string fitness;
  };

  uint32_t mu_, robots_;
  std::map<uint64_t, Root> roots_;
  std::vector<uint64_t> unknown_;
  int last_line_ = 0;
  PhylogenyCounts counts_;
};

}  // namespace swarm::report
