#pragma once
// Loading an experiment file (idl/experiment.proto, protobuf text format).
// A bad file is refused with "file:line:column: field: reason" so a person
// can fix it without reading the code (docs/design.md, "Data at rest and on the wire").

#include <memory>
#include <string>
#include <vector>

#include "experiment.pb.h"

namespace swarm::experiment {

struct ConfigError {
  std::string file;
  int line = 0;    // 1-based; 0 = not tied to a line
  int column = 0;  // 1-based; 0 = unknown
  std::string field;   // dotted path, e.g. "evolution.mu"; may be empty
  std::string reason;
  std::string to_string() const;
};

std::string to_string(const std::vector<ConfigError>& errors);

// Evaluation times, newscast periods and timeouts longer than this (ticks)
// are refused: 10 million, two-thirds of the paper's whole run.
inline constexpr uint64_t kMaxTau = 10'000'000;
// Experiment files larger than this are refused.
inline constexpr uintmax_t kMaxExperimentFileBytes = 1u << 20;
// A run's name names its folder under runs/: 1-100 of [A-Za-z0-9._-], not
// starting with '.' (so no "..", no '/', nothing a file system would mangle).
bool run_name_is_plain(const std::string& name);

class ExperimentFile {
 public:
  ExperimentFile();
  ~ExperimentFile();

  // Reads and parses the file at `path`. A missing or unreadable file is an error.
  std::vector<ConfigError> load(const std::string& path);
  // Parses `text`, named `file` in messages. Checks syntax, field names and
  // types, and every field's own range. Empty result = usable.
  std::vector<ConfigError> parse(const std::string& text, const std::string& file);

  const proto::Experiment& experiment() const { return exp_; }
  proto::Experiment& mutable_experiment() { return exp_; }
  const std::string& file() const { return file_; }

  // An error about `field_path` (dotted, e.g. "tau.self_adaptive.min"),
  // located at the line where the file set it (or the nearest enclosing
  // message that it set); for checks made after parsing. `index` picks the
  // occurrence of a repeated field on the path (e.g. the second crash).
  ConfigError error_at(const std::string& field_path, const std::string& reason, int index = 0) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  proto::Experiment exp_;
  std::string file_;
};

}  // namespace swarm::experiment
