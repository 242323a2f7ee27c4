#pragma once
// The rows of a run's evaluations.csv (written by monitor/run_outputs.h) as
// the report's commands read them: the header's columns found by name, then
// each row's fields parsed into an EvaluationRow. Shared by --tau-selection
// (report/lineage.h), --spread (report/spread.h) and --phylogeny
// (report/phylogeny.h). Only the columns a command asks for must exist and
// are parsed; the row must still have as many fields as the header.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace swarm::report {

// The next line, without its '\n'; false at the end.
using NextLine = std::function<bool(std::string&)>;

// The columns a reader needs (OR them together).
enum EvaluationColumn : unsigned {
  kRobotColumn = 1u << 0,    // robot_id
  kTickColumn = 1u << 1,     // tick: the tick the evaluation ended
  kTauColumn = 1u << 2,      // tau, in ticks (> 0)
  kFitnessColumn = 1u << 3,  // fitness of this evaluation
  kIsChildColumn = 1u << 4,  // is_child: 1 a child's (first) evaluation, 0 a re-evaluation
  kGenomeColumn = 1u << 5,   // genome_id
  kParentColumns = 1u << 6,  // parent_a, parent_b (0 for an initial genome)
};

struct EvaluationRow {
  uint64_t robot = 0;
  uint64_t tick = 0;
  uint64_t tau = 0;
  double fitness = 0.0;
  std::string fitness_text;  // as written (%.17g: copying it is exact)
  bool is_child = false;
  uint64_t genome_id = 0;
  uint64_t parent_a = 0;
  uint64_t parent_b = 0;
};

class EvaluationReader {
 public:
  // `file` names the source in messages.
  EvaluationReader(const NextLine& next_line, std::string file, unsigned columns);

  // The header line. "" or "<file>: empty (no header)", or "<file>:1: not an
  // evaluations file: no column 'tau' (needs tick, tau, ...)".
  std::string read_header();
  // The next row into `row`. false at the end, or at a malformed row: then
  // error() says where, unless it was the file's last line (a run still
  // writing, or killed mid-row), which is ignored.
  bool next(EvaluationRow* row);
  // "" or "<file>:<line>: not an evaluation row".
  const std::string& error() const { return error_; }
  // What is wrong with that row: "column 'tau': 'x' is not a whole number".
  const std::string& why() const { return why_; }
  // error() and why() together.
  std::string message() const { return why_.empty() ? error_ : error_ + ": " + why_; }
  // The file line of the last row returned (or refused); 1 after the header.
  int line() const { return line_; }
  const std::string& file() const { return file_; }

 private:
  std::string parse(const std::vector<std::string>& fields, EvaluationRow* row) const;

  NextLine next_line_;
  std::string file_;
  unsigned columns_;
  size_t fields_ = 0;  // the header's
  int robot_ = -1, tick_ = -1, tau_ = -1, fitness_ = -1, child_ = -1, id_ = -1, a_ = -1, b_ = -1;
  int line_ = 0;
  std::string error_, why_;
};

}  // namespace swarm::report
