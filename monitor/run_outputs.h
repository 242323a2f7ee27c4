#pragma once
// The files of one run's folder (DESIGN.md §8): timeseries.csv (one row per
// sample), evaluations.csv (one row per evaluation report). Rows are flushed
// as they come, so a stopped run keeps everything written; a resumed run
// truncates each file back to the byte offset its checkpoint recorded, so no
// row is lost or duplicated.

#include <cstdint>
#include <cstdio>
#include <string>

#include "common/messages.h"
#include "monitor/swarm_metrics.h"

namespace swarm::monitor {

struct OutputOffsets {
  uint64_t timeseries = 0;
  uint64_t evaluations = 0;
};

class RunOutputs {
 public:
  RunOutputs() = default;
  ~RunOutputs();
  RunOutputs(const RunOutputs&) = delete;
  RunOutputs& operator=(const RunOutputs&) = delete;

  // Creates `dir` if needed and opens both files fresh (with headers), or,
  // with `resume`, truncates them to `resume_at` and appends. "" on success.
  std::string open(const std::string& dir, bool resume, const OutputOffsets& resume_at);
  void write_sample(const Sample& s);
  void write_evaluation(const EvaluationReport& r);
  // Flushes to the OS and returns the current offsets (for a checkpoint).
  OutputOffsets flush();
  void close();

  static std::string timeseries_header();
  static std::string evaluations_header();

 private:
  FILE* timeseries_ = nullptr;
  FILE* evaluations_ = nullptr;
};

// Writes `content` to dir/name atomically (temporary file, then rename), so a
// reader never sees half a file.
std::string write_file_atomically(const std::string& dir, const std::string& name,
                                  const std::string& content);

}  // namespace swarm::monitor
