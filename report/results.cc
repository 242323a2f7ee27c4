#include "report/results.h"

#include <set>

namespace swarm::report {
namespace {

// The runner marks a phase (or the whole run) with no counted sample by
// convergence -1 (monitor/swarm_metrics.h): with any sample, the first one at
// or above 90% of the maximum exists. Its plateau of 0 is then no measurement.
bool measured(const proto::PhaseSummary& p) { return p.convergence_ticks() >= 0; }

// A phase counts for a run if the run got into it and it holds a sample.
bool phase_counts(const Run& r, int k) {
  if (k >= r.summary.phases_size() || !measured(r.summary.phases(k))) return false;
  return r.complete || r.summary.phases(k).start_tick() < r.summary.ticks_done();
}

}  // namespace

std::map<int, StaticPlateau> static_plateaus(const std::vector<ScenarioTable>& tables) {
  std::map<int, StaticPlateau> out;
  for (const ScenarioTable& t : tables) {
    const int s = static_season(t.scenario);
    if (s == 0) continue;
    for (const TauRow& row : t.rows) {
      if (row.plateau.n == 0) continue;
      auto it = out.find(s);
      if (it == out.end() || row.plateau.mean > it->second.value) {
        out[s] = {row.plateau.mean, row.tau_label};
      }
    }
  }
  return out;
}

Results summarise(const std::vector<Run>& runs) {
  Results res;
  const Grouped groups = group_runs(runs);
  std::vector<std::vector<std::vector<const Run*>>> members;  // parallel to res.scenarios rows
  for (const auto& [scenario, rows] : groups) {
    ScenarioTable t;
    t.scenario = scenario;
    const Run* most = nullptr;
    for (const auto& [tau, rs] : rows) {
      for (const Run* r : rs) {
        if (most == nullptr || r->summary.phases_size() > most->summary.phases_size()) most = r;
      }
    }
    if (most != nullptr && most->summary.phases_size() > 1) {
      t.dynamic = true;
      for (int k = 0; k < most->summary.phases_size(); ++k) {
        t.phase_seasons.push_back(most->summary.phases(k).season());
        if (k > 0) t.switch_ticks.push_back(most->summary.phases(k).start_tick());
      }
    }
    std::vector<std::vector<const Run*>> mem;
    for (const auto& [tau, rs] : rows) {
      TauRow row;
      row.tau_label = tau;
      row.runs = static_cast<int>(rs.size());
      std::vector<double> plateau, conv;
      for (const Run* r : rs) {
        ++res.runs;
        if (!r->complete) {
          ++row.incomplete;
          ++res.incomplete;
        }
        if (!measured(r->summary.overall())) {
          ++row.unmeasured;
          continue;
        }
        plateau.push_back(r->summary.overall().plateau());
        conv.push_back(static_cast<double>(r->summary.overall().convergence_ticks()));
      }
      row.plateau = mean_ci(plateau);
      row.convergence = mean_ci(conv);
      t.rows.push_back(row);
      mem.push_back(rs);
    }
    res.scenarios.push_back(t);
    members.push_back(mem);
  }

  res.static_plateau = static_plateaus(res.scenarios);
  std::set<int> missing;
  for (size_t i = 0; i < res.scenarios.size(); ++i) {
    ScenarioTable& t = res.scenarios[i];
    if (!t.dynamic) continue;
    for (size_t j = 0; j < t.rows.size(); ++j) {
      TauRow& row = t.rows[j];
      row.normalised.resize(t.phase_seasons.size());
      for (size_t k = 0; k < t.phase_seasons.size(); ++k) {
        const auto sp = res.static_plateau.find(t.phase_seasons[k]);
        if (sp == res.static_plateau.end() || !(sp->second.value > 0)) {
          missing.insert(t.phase_seasons[k]);
          continue;
        }
        std::vector<double> v;
        for (const Run* r : members[i][j]) {
          if (phase_counts(*r, static_cast<int>(k)) &&
              r->summary.phases(static_cast<int>(k)).season() == t.phase_seasons[k]) {
            v.push_back(r->summary.phases(static_cast<int>(k)).plateau() / sp->second.value);
          }
        }
        row.normalised[k] = mean_ci(v);
      }
    }
  }
  for (int s : missing) {
    res.notes.push_back("no runs of scenario season" + std::to_string(s) +
                        " (or a zero plateau): dynamic scenarios are not normalised for season " +
                        std::to_string(s));
  }
  return res;
}

}  // namespace swarm::report
