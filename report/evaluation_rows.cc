#include "report/evaluation_rows.h"

#include <charconv>
#include <cmath>
#include <iterator>
#include <utility>

#include "util/text.h"

namespace swarm::report {
namespace {

struct ColumnName {
  EvaluationColumn column;
  const char* name;
};
// In the file's order (monitor/run_outputs.cc, evaluations_header()).
constexpr ColumnName kNames[] = {
    {kRobotColumn, "robot_id"}, {kTickColumn, "tick"},       {kTauColumn, "tau"},
    {kFitnessColumn, "fitness"}, {kIsChildColumn, "is_child"}, {kGenomeColumn, "genome_id"},
    {kParentColumns, "parent_a"}, {kParentColumns, "parent_b"},
};

bool parse_double(const std::string& s, double* out) {
  if (s.empty()) return false;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), *out);
  return ec == std::errc() && p == s.data() + s.size() && std::isfinite(*out);
}

}  // namespace

EvaluationReader::EvaluationReader(const NextLine& next_line, std::string file, unsigned columns)
    : next_line_(next_line), file_(std::move(file)), columns_(columns) {}

std::string EvaluationReader::read_header() {
  std::string line;
  if (!next_line_(line)) return file_ + ": empty (no header)";
  line_ = 1;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> header = util::split(line, ',');
  fields_ = header.size();
  int* const where[] = {&robot_, &tick_, &tau_, &fitness_, &child_, &id_, &a_, &b_};
  std::string needs, missing;
  for (size_t k = 0; k < std::size(kNames); ++k) {
    if ((columns_ & kNames[k].column) == 0) continue;
    needs += (needs.empty() ? "" : ", ") + std::string(kNames[k].name);
    for (size_t i = 0; i < header.size(); ++i) {
      if (header[i] == kNames[k].name) *where[k] = static_cast<int>(i);
    }
    if (*where[k] < 0 && missing.empty()) missing = kNames[k].name;
  }
  if (!missing.empty()) {
    return file_ + ":1: not an evaluations file: no column '" + missing + "' (needs " + needs + ")";
  }
  return "";
}

std::string EvaluationReader::parse(const std::vector<std::string>& f, EvaluationRow* row) const {
  if (f.size() != fields_) {
    return "expected " + std::to_string(fields_) + " fields as in the header, found " + std::to_string(f.size());
  }
  const auto whole = [&](int col, const char* name, uint64_t* out) -> std::string {
    if (col < 0 || util::parse_u64(f[col], out)) return "";
    return std::string("column '") + name + "': '" + f[col] + "' is not a whole number";
  };
  std::string e;
  uint64_t child = 0;
  if (e.empty()) e = whole(robot_, "robot_id", &row->robot);
  if (e.empty()) e = whole(tick_, "tick", &row->tick);
  if (e.empty()) e = whole(tau_, "tau", &row->tau);
  if (e.empty() && tau_ >= 0 && row->tau == 0) e = "column 'tau': 0 is no evaluation time";
  if (e.empty() && fitness_ >= 0) {
    row->fitness_text = f[fitness_];
    if (!parse_double(f[fitness_], &row->fitness)) e = "column 'fitness': '" + f[fitness_] + "' is not a number";
  }
  if (e.empty()) e = whole(child_, "is_child", &child);
  if (e.empty() && child > 1) e = "column 'is_child': '" + f[child_] + "' is neither 0 nor 1";
  row->is_child = child == 1;
  if (e.empty()) e = whole(id_, "genome_id", &row->genome_id);
  if (e.empty()) e = whole(a_, "parent_a", &row->parent_a);
  if (e.empty()) e = whole(b_, "parent_b", &row->parent_b);
  return e;
}

bool EvaluationReader::next(EvaluationRow* row) {
  std::string line;
  while (next_line_(line)) {
    ++line_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::string why = parse(util::split(line, ','), row);
    if (why.empty()) return true;
    std::string rest;
    if (!next_line_(rest)) return false;  // a last row cut off by a run still writing: ignored
    error_ = file_ + ":" + std::to_string(line_) + ": not an evaluation row";
    why_ = why;
    return false;
  }
  return false;
}

}  // namespace swarm::report
