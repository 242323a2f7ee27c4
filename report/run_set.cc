#include "report/run_set.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "util/file_io.h"
#include "report/csv_table.h"
#include "report/report_numbers.h"
#include "monitor/run_folder.h"
#include "monitor/summary.h"

namespace swarm::report {
namespace {
namespace fs = std::filesystem;

std::string run_name(const Run& r) {
  return r.scenario + " tau-" + r.tau_label + " seed-" + std::to_string(r.seed);
}

}  // namespace

int static_season(const std::string& scenario) {
  if (scenario.rfind("season", 0) != 0 || scenario.size() == 6) return 0;
  int s = 0;
  const auto [p, ec] = std::from_chars(scenario.data() + 6, scenario.data() + scenario.size(), s);
  return ec == std::errc() && p == scenario.data() + scenario.size() ? s : 0;
}

std::string load_run(const std::string& dir, Run* out) {
  out->dir = dir;
  const std::string summary_path = (fs::path(dir) / monitor::kSummaryFile).string();
  std::string json;
  if (!util::read_file(summary_path, &json)) return summary_path + ": cannot read";
  out->summary.Clear();
  if (auto e = monitor::from_json(json, &out->summary); !e.empty()) {
    return summary_path + ": not a run summary: " + e;
  }
  out->complete = out->summary.complete();

  const std::string ts_path = (fs::path(dir) / monitor::kTimeseriesFile).string();
  CsvTable t;
  if (auto e = read_csv(ts_path, &t); !e.empty()) return e;
  auto col = [&](const std::string& name, int* c) -> std::string {
    *c = t.column(name);
    return *c < 0 ? ts_path + ":1: no column '" + name + "' in the header" : "";
  };
  int c_tick, c_season, c_fw, c_tau;
  std::array<int, monitor::kTauBins> c_bins{};
  for (auto [name, c] : {std::pair{"tick", &c_tick}, {"season", &c_season},
                         {"fitness_w", &c_fw}, {"mean_tau", &c_tau}}) {
    if (auto e = col(name, c); !e.empty()) return e;
  }
  for (int b = 0; b < monitor::kTauBins; ++b) {
    if (auto e = col("tau_" + monitor::tau_bin_label(b), &c_bins[b]); !e.empty()) return e;
  }
  const double robots = out->summary.robots();
  out->ticks.clear();
  out->season.clear();
  out->fitness_w.clear();
  out->mean_tau.clear();
  out->tau_fraction.clear();
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const auto& row = t.rows[i];
    const std::string where = ts_path + ":" + std::to_string(t.lines[i]) + ": ";
    if (row[c_tick] < 0 || row[c_tick] != std::floor(row[c_tick])) {
      return where + "tick " + num(row[c_tick]) + " is not a whole number of ticks";
    }
    const auto tick = static_cast<uint64_t>(row[c_tick]);
    if (!out->ticks.empty() && tick <= out->ticks.back()) {
      return where + "tick " + std::to_string(tick) + " does not come after the previous row's " +
             std::to_string(out->ticks.back());
    }
    out->ticks.push_back(tick);
    out->season.push_back(static_cast<int>(row[c_season]));
    out->fitness_w.push_back(row[c_fw]);
    out->mean_tau.push_back(row[c_tau]);
    std::array<double, monitor::kTauBins> f{};
    double total = 0.0;
    for (int b = 0; b < monitor::kTauBins; ++b) total += row[c_bins[b]];
    const double denom = robots > 0 ? robots : std::max(total, 1.0);
    for (int b = 0; b < monitor::kTauBins; ++b) f[b] = row[c_bins[b]] / denom;
    out->tau_fraction.push_back(f);
  }
  return "";
}

bool scenario_before(const std::string& a, const std::string& b) {
  const int sa = static_season(a), sb = static_season(b);
  if ((sa > 0) != (sb > 0)) return sa > 0;
  if (sa > 0 && sa != sb) return sa < sb;
  return a < b;
}

bool tau_before(const std::string& a, const std::string& b) {
  const uint64_t ta = monitor::fixed_tau_of_label(a), tb = monitor::fixed_tau_of_label(b);
  if ((ta > 0) != (tb > 0)) return ta > 0;
  if (ta > 0 && ta != tb) return ta < tb;
  return a < b;
}

RunSet load_runs(const std::string& root) {
  RunSet set;
  std::error_code ec;
  if (!fs::is_directory(root, ec)) {
    set.notes.push_back(root + ": no such folder");
    return set;
  }
  auto subdirs = [](const fs::path& p) {
    std::vector<fs::path> v;
    std::error_code e;
    for (const auto& d : fs::directory_iterator(p, e)) {
      if (d.is_directory(e)) v.push_back(d.path());
    }
    std::sort(v.begin(), v.end());
    return v;
  };
  for (const fs::path& sdir : subdirs(root)) {
    for (const fs::path& tdir : subdirs(sdir)) {
      const std::string tname = tdir.filename().string();
      if (tname.rfind(monitor::kTauDirPrefix, 0) != 0) continue;
      for (const fs::path& rdir : subdirs(tdir)) {
        const std::string rname = rdir.filename().string();
        const size_t seed_at = std::strlen(monitor::kSeedDirPrefix);
        uint64_t seed = 0;
        if (rname.rfind(monitor::kSeedDirPrefix, 0) != 0) continue;
        const auto [p, e] =
            std::from_chars(rname.data() + seed_at, rname.data() + rname.size(), seed);
        if (e != std::errc() || p != rname.data() + rname.size()) continue;
        Run run;
        run.scenario = sdir.filename().string();
        run.tau_label = tname.substr(std::strlen(monitor::kTauDirPrefix));
        run.seed = seed;
        if (!fs::exists(rdir / monitor::kSummaryFile)) {
          set.notes.push_back(run_name(run) + ": no " + monitor::kSummaryFile +
                              " yet (not started?): not included");
          continue;
        }
        if (auto err = load_run(rdir.string(), &run); !err.empty()) {
          set.notes.push_back(err + ": " + run_name(run) + " not included");
          continue;
        }
        if (!run.complete) {
          set.notes.push_back(run_name(run) + ": incomplete (" +
                              std::to_string(run.summary.ticks_done()) + " of " +
                              std::to_string(run.summary.ticks_planned()) +
                              " ticks): included as far as it got");
        }
        if (!run.summary.tau_mode().empty() && run.summary.tau_mode() != run.tau_label) {
          set.notes.push_back(run_name(run) + ": " + monitor::kSummaryFile + " says tau_mode '" +
                              run.summary.tau_mode() + "': grouped by its folder name");
        }
        set.runs.push_back(std::move(run));
      }
    }
  }
  std::stable_sort(set.runs.begin(), set.runs.end(), [](const Run& a, const Run& b) {
    if (a.scenario != b.scenario) return scenario_before(a.scenario, b.scenario);
    if (a.tau_label != b.tau_label) return tau_before(a.tau_label, b.tau_label);
    return a.seed < b.seed;
  });
  return set;
}

Series fitness_series(const Run& run) { return {run.ticks, run.fitness_w}; }

std::string normalised_series(const Run& run, const std::map<int, double>& static_plateau,
                              Series* out) {
  out->ticks.clear();
  out->values.clear();
  for (size_t i = 0; i < run.ticks.size(); ++i) {
    const auto it = static_plateau.find(run.season[i]);
    if (it == static_plateau.end() || !(it->second > 0)) {
      return "no static plateau for season " + std::to_string(run.season[i]);
    }
    out->ticks.push_back(run.ticks[i]);
    out->values.push_back(run.fitness_w[i] / it->second);
  }
  return "";
}

Grouped group_runs(const std::vector<Run>& runs) {
  std::map<std::string, std::map<std::string, std::vector<const Run*>>> m;
  for (const Run& r : runs) m[r.scenario][r.tau_label].push_back(&r);
  Grouped g;
  for (auto& [scenario, taus] : m) {
    std::vector<std::pair<std::string, std::vector<const Run*>>> rows(taus.begin(), taus.end());
    std::sort(rows.begin(), rows.end(),
              [](const auto& a, const auto& b) { return tau_before(a.first, b.first); });
    g.emplace_back(scenario, std::move(rows));
  }
  std::sort(g.begin(), g.end(),
            [](const auto& a, const auto& b) { return scenario_before(a.first, b.first); });
  return g;
}

}  // namespace swarm::report
