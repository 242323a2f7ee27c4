#pragma once
// The runs of a grid as the report reads them: every run folder
// <root>/<scenario>/tau-<label>/seed-<S>/ (monitor/run_folder.h) with its
// summary.json and timeseries.csv, in display order.

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "report/statistics.h"
#include "monitor/swarm_metrics.h"
#include "summary.pb.h"

namespace swarm::report {

struct Run {
  std::string dir;
  std::string scenario;   // from the folder layout <scenario>/tau-<label>/seed-<S>
  std::string tau_label;  // "adaptive" or "fixed-<tau>"
  uint64_t seed = 0;
  proto::RunSummary summary;
  bool complete = false;
  // From timeseries.csv, one entry per sample.
  std::vector<uint64_t> ticks;
  std::vector<int> season;
  std::vector<double> fitness_w;
  std::vector<double> mean_tau;
  std::vector<std::array<double, monitor::kTauBins>> tau_fraction;  // of the robots
};

// Reads summary.json and timeseries.csv of one run folder. `scenario`,
// `tau_label`, `seed` are filled by the caller (load_runs) from the path.
// "" on success, else a message naming the file (and line).
std::string load_run(const std::string& dir, Run* out);

struct RunSet {
  std::vector<Run> runs;            // sorted: scenario, tau, seed
  std::vector<std::string> notes;   // folders skipped and why, incomplete runs
};
// Every <root>/<scenario>/tau-<label>/seed-<S>/ with a summary.json.
RunSet load_runs(const std::string& root);

// "season2" -> 2; 0 if the name is not season<digits>.
int static_season(const std::string& scenario);

// Display order: season1..3 before the others, then by name; fixed tau
// ascending, then adaptive.
bool scenario_before(const std::string& a, const std::string& b);
bool tau_before(const std::string& a, const std::string& b);

// Runs grouped by scenario, then tau label, in display order.
using Grouped = std::vector<std::pair<std::string, std::vector<std::pair<std::string,
                                                                         std::vector<const Run*>>>>>;
Grouped group_runs(const std::vector<Run>& runs);

Series fitness_series(const Run& run);
// F_W at each sample divided by the static plateau of that sample's season.
// "" on success, else which season has no static plateau.
std::string normalised_series(const Run& run, const std::map<int, double>& static_plateau,
                              Series* out);

}  // namespace swarm::report
