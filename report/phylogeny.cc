#include "report/phylogeny.h"

#include <algorithm>
#include <iterator>
#include <ostream>

namespace swarm::report {
namespace {

constexpr unsigned kColumns = kRobotColumn | kTickColumn | kTauColumn | kFitnessColumn | kIsChildColumn |
                              kGenomeColumn | kParentColumns;
constexpr uint64_t kSerialMask = (uint64_t{1} << kGenomeSerialBits) - 1;

void sort_unique(std::vector<uint64_t>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

// What makes a child row unusable here, beyond the reader's checks.
std::string child_problem(const EvaluationRow& r) {
  if (r.parent_a == 0 || r.parent_b == 0) return "a child row with parent 0 (no genome has id 0)";
  if (r.tick < r.tau) {
    return "column 'tick': " + std::to_string(r.tick) + " is before an evaluation of tau " + std::to_string(r.tau) +
           " ticks could end";
  }
  return "";
}

std::string refuse(const EvaluationReader& in, const std::string& why) {
  return in.file() + ":" + std::to_string(in.line()) + ": not an evaluation row: " + why;
}

}  // namespace

std::string Phylogeny::scan(const NextLine& next_line, const std::string& file) {
  roots_.clear();
  unknown_.clear();
  counts_ = {};
  last_line_ = 0;
  EvaluationReader in(next_line, file, kColumns);
  if (std::string e = in.read_header(); !e.empty()) return e;
  last_line_ = in.line();
  // 8 bytes per child and per distinct parent; repeated parents (a good
  // genome is picked many times) are folded away as the list doubles.
  std::vector<uint64_t> born, named;
  size_t fold_at = size_t{1} << 20;
  EvaluationRow r;
  while (in.next(&r)) {
    if (r.is_child) {
      if (std::string why = child_problem(r); !why.empty()) return refuse(in, why);
      born.push_back(r.genome_id);
      named.push_back(r.parent_a);
      if (r.parent_b != r.parent_a) named.push_back(r.parent_b);
      if (named.size() >= fold_at) {
        sort_unique(named);
        fold_at = std::max(fold_at, 2 * named.size());
      }
    } else if (r.parent_a == 0 && r.parent_b == 0) {  // an initial genome's evaluation
      Root& root = roots_[r.genome_id];
      if (!root.evaluated || r.tick < root.tick) root = {true, r.tick, r.tau, r.fitness_text};
    }
    last_line_ = in.line();
  }
  if (!in.error().empty()) return in.message();
  std::sort(born.begin(), born.end());
  if (const auto twice = std::adjacent_find(born.begin(), born.end()); twice != born.end()) {
    return file + ": genome " + std::to_string(*twice) +
           " has two child rows (a genome is evaluated as a child once: two runs' rows in one file?)";
  }
  const auto is_born = [&](uint64_t id) { return std::binary_search(born.begin(), born.end(), id); };
  const auto is_initial = [&](uint64_t id) {
    const uint64_t serial = id & kSerialMask;
    return serial >= 1 && serial <= mu_;
  };
  sort_unique(named);
  for (uint64_t id : named) {
    if (is_born(id)) continue;
    if (roots_.count(id) != 0 || is_initial(id)) roots_.try_emplace(id);
    else unknown_.push_back(id);
  }
  for (uint64_t robot = 0; robot < robots_; ++robot) {
    for (uint64_t serial = 1; serial <= mu_; ++serial) roots_.try_emplace(robot << kGenomeSerialBits | serial);
  }
  for (auto it = roots_.begin(); it != roots_.end();) it = is_born(it->first) ? roots_.erase(it) : std::next(it);
  counts_ = {roots_.size(), born.size(), unknown_.size()};
  return "";
}

std::string Phylogeny::write(const NextLine& next_line, const std::string& file, std::ostream& out) const {
  EvaluationReader in(next_line, file, kColumns);
  if (std::string e = in.read_header(); !e.empty()) return e;
  std::string buf = kHeader;
  const auto no_ancestors = [&](uint64_t id) {
    buf += std::to_string(id);
    buf += ",[none],";
  };
  for (const auto& [id, root] : roots_) {
    no_ancestors(id);
    buf += "0,," + std::to_string(robot_of_genome(id)) + ",";
    if (root.evaluated) buf += std::to_string(root.tau) + "," + root.fitness;
    else buf += ",";
    buf += "\n";
  }
  for (uint64_t id : unknown_) {
    no_ancestors(id);
    buf += ",," + std::to_string(robot_of_genome(id)) + ",,\n";
  }
  uint64_t children = 0;
  EvaluationRow r;
  while (in.next(&r) && in.line() <= last_line_) {
    if (!r.is_child) continue;
    if (std::string why = child_problem(r); !why.empty()) return refuse(in, why);
    ++children;
    buf += std::to_string(r.genome_id);
    // RFC 4180: a field holding a comma is quoted; [a] and [none] are not.
    if (r.parent_a == r.parent_b) buf += ",[" + std::to_string(r.parent_a) + "],";
    else buf += ",\"[" + std::to_string(r.parent_a) + "," + std::to_string(r.parent_b) + "]\",";
    buf += std::to_string(r.tick - r.tau) + ",," + std::to_string(r.robot) + "," + std::to_string(r.tau) + "," +
           r.fitness_text + "\n";
    if (buf.size() >= (size_t{1} << 16)) {
      out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  }
  if (!in.error().empty() && in.line() <= last_line_) return in.message();
  if (children != counts_.children) {
    return file + ": changed between two readings (" + std::to_string(counts_.children) + " child rows, then " +
           std::to_string(children) + ")";
  }
  out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
  return "";
}

}  // namespace swarm::report
