#pragma once
// The report's numbers (paper §4): per scenario and tau setting, plateau and
// convergence time as mean over seeds with a 95% confidence interval and, in
// dynamic scenarios, each season phase's plateau normalised by the static
// plateau of that season.

#include <map>
#include <string>
#include <vector>

#include "report/run_set.h"
#include "report/statistics.h"

namespace swarm::report {

struct TauRow {
  std::string tau_label;
  int runs = 0;
  int incomplete = 0;
  int unmeasured = 0;              // no counted sample (convergence -1): not in the means
  MeanCi plateau;                  // overall plateau (max F_W)
  MeanCi convergence;              // ticks
  // Per phase: phase plateau / static plateau, over the runs that reached the
  // phase and have a sample in it.
  std::vector<MeanCi> normalised;
};

struct ScenarioTable {
  std::string scenario;
  bool dynamic = false;            // more than one season phase
  std::vector<int> phase_seasons;  // the season of each phase
  std::vector<uint64_t> switch_ticks;  // start ticks of phases after the first
  std::vector<TauRow> rows;        // in tau_before order
};

struct StaticPlateau {
  double value = 0.0;
  std::string tau_label;  // the setting with the best mean plateau
};

struct Results {
  std::string runs_root;
  int runs = 0;
  int incomplete = 0;
  std::vector<ScenarioTable> scenarios;        // in scenario_before order
  std::map<int, StaticPlateau> static_plateau; // season -> from scenario "season<s>"
  std::vector<std::string> notes;
};

// Static plateau of season s = max over tau settings of the mean plateau of
// scenario "season<s>" (paper §4's normalisation).
std::map<int, StaticPlateau> static_plateaus(const std::vector<ScenarioTable>& tables);

Results summarise(const std::vector<Run>& runs);

}  // namespace swarm::report
