#pragma once
// One run's folder (docs/experiments.md, "The run folder"; docs/tools.md):
// the names of its files, where it sits in a grid, and what state it is in.
// The runner, the sweep and the report all use this one spelling; it needs
// no simulation library because the sweep and the report do not link one.
//
// A folder is complete iff its summary.json parses and says "complete":
// true; partial iff it is not complete and checkpoint.pb exists (a stopped
// run, resumable); empty otherwise.

#include <cstdint>
#include <string>

namespace swarm::monitor {

// The files of a run folder.
inline constexpr const char* kSummaryFile = "summary.json";        // monitor/summary.h
inline constexpr const char* kCheckpointFile = "checkpoint.pb";    // idl/checkpoint.proto
inline constexpr const char* kTimeseriesFile = "timeseries.csv";   // monitor/run_outputs.h
// With compression, the file on disk has the suffix ".zst" added
// (util/output_file.h); readers give this name (util/line_reader.h).
inline constexpr const char* kEvaluationsFile = "evaluations.csv";
inline constexpr const char* kRunLogFile = "run.log";  // the sweep's copy of the runner's output

// A grid of runs: <root>/<scenario>/tau-<label>/seed-<S>/.
inline constexpr const char* kTauDirPrefix = "tau-";
inline constexpr const char* kSeedDirPrefix = "seed-";

// The label of a tau setting, "adaptive" or "fixed-<tau>": how runs are told
// apart in folder names (tau-<label>) and in summary.json's tau_mode.
std::string tau_label(bool self_adaptive, uint64_t fixed_tau);
// The same from a tau setting as swarm_run's --tau takes it: "adaptive" or
// a number of ticks ("256" -> "fixed-256").
std::string tau_label(const std::string& tau);
// The fixed tau of a label ("fixed-256" -> 256), 0 for anything else.
uint64_t fixed_tau_of_label(const std::string& label);

enum class RunFolder { kEmpty, kPartial, kComplete };

struct RunFolderInfo {
  RunFolder state = RunFolder::kEmpty;
  uint64_t ticks_planned = 0;  // from summary.json, 0 if none
  // Any of a run's files is there (summary, time series, evaluations,
  // checkpoint): an empty folder with files holds what a run left behind.
  bool has_run_files = false;
};
// A missing folder is empty.
RunFolderInfo inspect_run_folder(const std::string& dir);

}  // namespace swarm::monitor
