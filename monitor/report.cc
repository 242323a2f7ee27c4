#include "monitor/report.h"

#include "common/file_io.h"
#include "common/line_reader.h"
#include "common/text.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <ostream>
#include <set>
#include <sstream>

#include "monitor/run_folder.h"
#include "monitor/run_outputs.h"
#include "monitor/summary.h"

namespace swarm::report {
namespace {
namespace fs = std::filesystem;


bool parse_double(const std::string& s, double* out) {
  if (s.empty()) return false;
  const char* b = s.data();
  if (*b == '+') ++b;
  const auto [p, ec] = std::from_chars(b, s.data() + s.size(), *out);
  return ec == std::errc() && p == s.data() + s.size();
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// Number in a data file or the CSV: enough digits, NaN as gnuplot reads it.
std::string num(double v) {
  if (std::isnan(v)) return "NaN";
  return fmt("%.6g", v);
}

// "season2" -> 2; 0 if the name is not season<digits>.
int static_season(const std::string& scenario) {
  if (scenario.rfind("season", 0) != 0 || scenario.size() == 6) return 0;
  int s = 0;
  const auto [p, ec] = std::from_chars(scenario.data() + 6, scenario.data() + scenario.size(), s);
  return ec == std::errc() && p == scenario.data() + scenario.size() ? s : 0;
}

// Fixed tau value of a label ("fixed-256" -> 256), 0 for anything else.
uint64_t fixed_tau(const std::string& label) {
  if (label.rfind("fixed-", 0) != 0) return 0;
  uint64_t t = 0;
  const auto [p, ec] = std::from_chars(label.data() + 6, label.data() + label.size(), t);
  return ec == std::errc() && p == label.data() + label.size() ? t : 0;
}

std::string run_name(const Run& r) {
  return r.scenario + " tau-" + r.tau_label + " seed-" + std::to_string(r.seed);
}

// Student t quantiles t_{0.975, df} for df = 1..30 (standard tables).
constexpr double kT975[30] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                              2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                              2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                              2.060,  2.056, 2.052, 2.048, 2.045, 2.042};

}  // namespace

// ---------------------------------------------------------------- CSV

int CsvTable::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

namespace {

// parse_csv's rules over any source of lines: `next` gives a line (without
// '\n') and whether it was terminated, false at the end.
using NextLine = std::function<bool(std::string* line, bool* terminated)>;

std::string parse_csv_lines(const NextLine& next, const std::string& file, CsvTable* out) {
  *out = CsvTable{};
  int line_no = 0;
  bool have_header = false;
  std::string line;
  bool terminated = true;
  while (next(&line, &terminated)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = file + ":" + std::to_string(line_no) + ": ";
    if (!have_header) {
      if (trim(line).empty()) return where + "empty header line";
      out->header = split(line, ',');
      have_header = true;
      continue;
    }
    if (trim(line).empty()) continue;
    const std::vector<std::string> fields = split(line, ',');
    std::string err;
    std::vector<double> row(fields.size());
    if (fields.size() != out->header.size()) {
      err = "expected " + std::to_string(out->header.size()) + " fields as in the header, found " +
            std::to_string(fields.size());
    } else {
      for (size_t i = 0; i < fields.size() && err.empty(); ++i) {
        if (!parse_double(fields[i], &row[i])) {
          err = "field " + std::to_string(i + 1) + " (" + out->header[i] + ") '" + fields[i] +
                "' is not a number";
        }
      }
    }
    if (!err.empty()) {
      if (!terminated) {  // a run killed mid-write: drop the half row
        out->dropped_partial_last_line = true;
        break;
      }
      return where + err;
    }
    out->rows.push_back(std::move(row));
    out->lines.push_back(line_no);
  }
  if (!have_header) return file + ":1: empty file (no header line)";
  return "";
}

}  // namespace

std::string parse_csv(const std::string& text, const std::string& file, CsvTable* out) {
  size_t pos = 0;
  return parse_csv_lines(
      [&](std::string* line, bool* terminated) {
        if (pos >= text.size()) return false;
        const size_t nl = text.find('\n', pos);
        *terminated = nl != std::string::npos;
        line->assign(text, pos, *terminated ? nl - pos : std::string::npos);
        pos = *terminated ? nl + 1 : text.size();
        return true;
      },
      file, out);
}

// X.csv or X.csv.zst, read line by line (common/line_reader.h).
std::string read_csv(const std::string& path, CsvTable* out) {
  LineReader reader;
  if (auto e = reader.open(path); !e.empty()) return e;
  const auto err = parse_csv_lines(
      [&](std::string* line, bool* terminated) { return reader.next(line, terminated); },
      reader.path(), out);
  // A damaged file ends the lines early: say why, not what that looked like.
  return reader.error().empty() ? err : reader.error();
}

// ---------------------------------------------------------------- statistics

double student_t975(int df) {
  if (df < 1) return 0.0;
  return df <= 30 ? kT975[df - 1] : 1.96;
}

MeanCi mean_ci(const std::vector<double>& xs) {
  MeanCi m;
  m.n = static_cast<int>(xs.size());
  if (m.n == 0) return m;
  double sum = 0.0;
  for (double x : xs) sum += x;
  m.mean = sum / m.n;
  if (m.n < 2) return m;
  double ss = 0.0;
  for (double x : xs) ss += (x - m.mean) * (x - m.mean);
  m.sd = std::sqrt(ss / (m.n - 1));
  m.half_width = student_t975(m.n - 1) * m.sd / std::sqrt(static_cast<double>(m.n));
  return m;
}

Band aggregate(const std::vector<Series>& seeds) {
  Band b;
  b.n = static_cast<int>(seeds.size());
  if (seeds.empty()) return b;
  std::vector<uint64_t> common = seeds[0].ticks;
  for (size_t k = 1; k < seeds.size(); ++k) {
    std::vector<uint64_t> both;
    std::set_intersection(common.begin(), common.end(), seeds[k].ticks.begin(),
                          seeds[k].ticks.end(), std::back_inserter(both));
    common.swap(both);
  }
  std::vector<size_t> at(seeds.size(), 0);
  std::vector<double> v(seeds.size());
  for (uint64_t t : common) {
    for (size_t k = 0; k < seeds.size(); ++k) {
      while (seeds[k].ticks[at[k]] < t) ++at[k];  // t is in every seed's ticks
      v[k] = seeds[k].values[at[k]];
    }
    const MeanCi m = mean_ci(v);
    b.ticks.push_back(t);
    b.mean.push_back(m.mean);
    b.half_width.push_back(m.half_width);
  }
  return b;
}

// ---------------------------------------------------------------- runs

std::string load_run(const std::string& dir, Run* out) {
  out->dir = dir;
  const std::string summary_path = (fs::path(dir) / monitor::kSummaryFile).string();
  std::string json;
  if (!read_file(summary_path, &json)) return summary_path + ": cannot read";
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
  const uint64_t ta = fixed_tau(a), tb = fixed_tau(b);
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
          set.notes.push_back(run_name(run) + ": summary.json says tau_mode '" +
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

// ---------------------------------------------------------------- tables

namespace {

// Runs grouped by scenario, then tau label, in display order.
using Grouped = std::vector<std::pair<std::string, std::vector<std::pair<std::string,
                                                                         std::vector<const Run*>>>>>;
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

namespace {

std::string fmt_ci(const MeanCi& m, const char* f) {
  if (m.n == 0) return "n/a";
  if (!m.has_ci()) return fmt(f, m.mean) + " (n=1, no CI)";
  return fmt(f, m.mean) + " ± " + fmt(f, m.half_width);
}

std::string season_heading(const ScenarioTable& t, size_t k) {
  int same = 0;
  for (int s : t.phase_seasons) same += s == t.phase_seasons[k];
  std::string h = "season " + std::to_string(t.phase_seasons[k]);
  if (same > 1) h += " (phase " + std::to_string(k + 1) + ")";
  return h;
}

bool drawn(const std::vector<std::string>& figures, const std::string& name) {
  return std::find(figures.begin(), figures.end(), name) != figures.end();
}

}  // namespace

std::string render_markdown(const Results& r, const std::vector<std::string>& figures_drawn,
                            const std::string& figure_note) {
  std::ostringstream o;
  o << "# Results\n\n"
    << "Generated by `swarm_report` from `" << r.runs_root << "`: " << r.runs << " runs in "
    << r.scenarios.size() << " scenarios";
  if (r.incomplete > 0) o << " (" << r.incomplete << " incomplete, counted as far as they got)";
  o << ".\n\n"
    << "Plateau = the maximum of F_W, the swarm fitness smoothed over the window W; convergence = "
       "ticks until F_W first reaches 90% of the plateau (paper §4); runs without a sample "
       "(convergence -1 in summary.json) are counted in *runs* but not in the means. Each cell is the mean over seeds ± the half-width of its 95% confidence interval, "
       "t_{0.975,n-1} · sd / √n. In dynamic scenarios each season phase's plateau is divided by "
       "the static plateau of that season: the best mean plateau over the tau settings of "
       "scenario `season<s>` (paper Fig. 4). See docs/tools.md.\n\n";
  if (!figure_note.empty()) o << "**" << figure_note << "**\n\n";
  if (!r.static_plateau.empty()) {
    o << "Static plateaus used for normalisation:";
    bool first = true;
    for (const auto& [s, sp] : r.static_plateau) {
      o << (first ? " " : "; ") << "season " << s << " = " << fmt("%.3f", sp.value) << " (tau-"
        << sp.tau_label << ")";
      first = false;
    }
    o << ".\n\n";
  }
  for (const ScenarioTable& t : r.scenarios) {
    o << "## " << t.scenario << "\n\n";
    const std::string base = "fig_" + t.scenario;
    if (drawn(figures_drawn, base)) {
      o << "![" << t.scenario << ": F_W over time per tau setting](" << base << ".png)\n\n";
    }
    if (drawn(figures_drawn, base + "_normalised")) {
      o << "![" << t.scenario << ": F_W normalised by the static plateaus](" << base
        << "_normalised.png)\n\n";
    }
    if (drawn(figures_drawn, base + "_tau")) {
      o << "![" << t.scenario << ": tau distribution of the self-adaptive runs](" << base
        << "_tau.png)\n\n";
    }
    o << "| tau | runs (n) | plateau | convergence (ticks) |";
    for (size_t k = 0; k < t.phase_seasons.size(); ++k) {
      o << " " << season_heading(t, k) << " normalised |";
    }
    o << "\n|---|---:|---:|---:|";
    for (size_t k = 0; k < t.phase_seasons.size(); ++k) o << "---:|";
    o << "\n";
    for (const TauRow& row : t.rows) {
      o << "| " << row.tau_label << " | " << row.runs;
      if (row.incomplete > 0 || row.unmeasured > 0) {
        o << " (";
        if (row.incomplete > 0) o << row.incomplete << " incomplete";
        if (row.incomplete > 0 && row.unmeasured > 0) o << ", ";
        if (row.unmeasured > 0) o << row.unmeasured << " without a sample";
        o << ")";
      }
      o << " | " << fmt_ci(row.plateau, "%.3f") << " | " << fmt_ci(row.convergence, "%.0f")
        << " |";
      for (size_t k = 0; k < t.phase_seasons.size(); ++k) {
        o << " " << (k < row.normalised.size() ? fmt_ci(row.normalised[k], "%.3f") : "n/a")
          << " |";
      }
      o << "\n";
    }
    o << "\n";
  }
  if (!r.notes.empty()) {
    o << "## Notes\n\n";
    for (const auto& n : r.notes) o << "- " << n << "\n";
    o << "\n";
  }
  return o.str();
}

std::string render_csv(const Results& r) {
  size_t phases = 0;
  for (const auto& t : r.scenarios) phases = std::max(phases, t.phase_seasons.size());
  std::ostringstream o;
  o << "scenario,tau,runs,incomplete,plateau_runs,plateau_mean,plateau_ci95,convergence_runs,"
       "convergence_mean,convergence_ci95";
  for (size_t k = 1; k <= phases; ++k) {
    o << ",phase" << k << "_season,phase" << k << "_norm_mean,phase" << k << "_norm_ci95";
  }
  o << "\n";
  auto cell = [](const MeanCi& m, bool ci) {
    if (m.n == 0 || (ci && !m.has_ci())) return std::string();
    return num(ci ? m.half_width : m.mean);
  };
  for (const auto& t : r.scenarios) {
    for (const auto& row : t.rows) {
      o << t.scenario << "," << row.tau_label << "," << row.runs << "," << row.incomplete << ","
        << row.plateau.n << "," << cell(row.plateau, false) << "," << cell(row.plateau, true) << ","
        << row.convergence.n << "," << cell(row.convergence, false) << ","
        << cell(row.convergence, true);
      for (size_t k = 0; k < phases; ++k) {
        if (k < t.phase_seasons.size() && k < row.normalised.size()) {
          o << "," << t.phase_seasons[k] << "," << cell(row.normalised[k], false) << ","
            << cell(row.normalised[k], true);
        } else {
          o << ",,,";
        }
      }
      o << "\n";
    }
  }
  return o.str();
}

// ---------------------------------------------------------------- figures

namespace {

// One colour per tau setting, the same in every figure.
std::string tau_colour(const std::string& label) {
  static const std::map<uint64_t, std::string> fixed = {
      {64, "#e41a1c"},  {128, "#ff7f00"},  {256, "#4daf4a"},
      {512, "#377eb8"}, {1024, "#984ea3"}, {2048, "#a65628"}};
  if (label == "adaptive") return "#000000";
  const auto it = fixed.find(fixed_tau(label));
  if (it != fixed.end()) return it->second;
  static const char* other[] = {"#f781bf", "#999999", "#66c2a5", "#e6ab02"};
  return other[std::hash<std::string>{}(label) % 4];
}

// Viridis-like, short tau dark, long tau light.
constexpr const char* kBinColours[monitor::kTauBins] = {
    "#440154", "#46327e", "#365c8d", "#277f8e", "#1fa187", "#4ac16d", "#a0da39", "#fde725"};

std::string bin_title(int b) {
  const uint32_t lo = monitor::kTauBinBase << (b > 0 ? b - 1 : 0);
  if (b == 0) return "tau < " + std::to_string(monitor::kTauBinBase);
  if (b == monitor::kTauBins - 1) return "tau >= " + std::to_string(lo);
  return "tau " + std::to_string(lo) + "-" + std::to_string(2 * lo - 1);
}

struct Axis {
  double scale = 1.0;
  std::string label = "time (ticks)";
  std::string x() const {
    return scale == 1.0 ? "1" : "($1/" + fmt("%.0f", scale) + ")";
  }
};

Axis time_axis(uint64_t max_tick) {
  Axis a;
  if (max_tick >= 1000000) {
    a.scale = 1e6;
    a.label = "time (million ticks)";
  } else if (max_tick >= 1000) {
    a.scale = 1e3;
    a.label = "time (thousand ticks)";
  }
  return a;
}

std::string preamble(const std::string& name, const std::string& what,
                     const std::string& terminal, const std::string& title) {
  std::ostringstream o;
  o << "# " << name << ": " << what << "\n"
    << "# Written by swarm_report; re-plot with: gnuplot " << name << ".gp (in this folder)\n";
  if (terminal == "pngcairo") {
    o << "set terminal pngcairo size 1100,620 font ',11' noenhanced\n";
  } else {
    o << "set terminal png truecolor size 1100,620 noenhanced\n";
  }
  o << "set output '" << name << ".png'\n"
    << "set title '" << title << "'\n"
    << "set grid\n"
    << "set key outside right top\n";
  return o.str();
}

std::string clean(std::string s) {  // inside gnuplot '...' strings
  s.erase(std::remove(s.begin(), s.end(), '\''), s.end());
  return s;
}

// F_W bands, one per tau setting; `value` maps a run to its series.
template <typename F>
bool band_figure(const std::string& name, const std::string& title, const std::string& ylabel,
                 const std::vector<std::pair<std::string, std::vector<const Run*>>>& rows,
                 const ScenarioTable& t, bool normalised, const std::string& terminal, F value,
                 Figure* fig, std::vector<std::string>* notes) {
  uint64_t max_tick = 0;
  for (const auto& [tau, rs] : rows) {
    for (const Run* r : rs) {
      if (!r->ticks.empty()) max_tick = std::max(max_tick, r->ticks.back());
    }
  }
  const Axis ax = time_axis(max_tick);
  std::ostringstream data, plot;
  data << "# " << name << ": " << title << "\n"
       << "# one block (gnuplot index) per tau setting; columns: tick mean lower upper\n"
       << "# (mean over seeds and the 95% confidence band, at the ticks all seeds share)\n";
  int index = 0;
  for (const auto& [tau, rs] : rows) {
    std::vector<Series> seeds;
    for (const Run* r : rs) seeds.push_back(value(*r));
    const Band b = aggregate(seeds);
    if (b.ticks.empty()) {
      notes->push_back(name + ": tau-" + tau + " left out: its " + std::to_string(rs.size()) +
                       " seeds share no sample tick");
      continue;
    }
    data << (index > 0 ? "\n\n" : "") << "# index " << index << ": tau-" << tau
         << " (n=" << b.n << ")\n";
    for (size_t i = 0; i < b.ticks.size(); ++i) {
      data << b.ticks[i] << " " << num(b.mean[i]) << " " << num(b.mean[i] - b.half_width[i])
           << " " << num(b.mean[i] + b.half_width[i]) << "\n";
    }
    const std::string c = tau_colour(tau);
    const std::string f = index == 0 ? "'" + name + ".dat'" : "''";
    plot << (index > 0 ? ", \\\n     " : "") << f << " index " << index << " using " << ax.x()
         << ":3:4 with filledcurves fc rgb '" << c << "' notitle, \\\n     '' index " << index
         << " using " << ax.x() << ":2 with lines lw " << (tau == "adaptive" ? 3 : 2)
         << " lc rgb '" << c << "' title 'tau-" << clean(tau) << " (n=" << b.n << ")'";
    ++index;
  }
  if (index == 0) return false;
  std::ostringstream s;
  s << preamble(name, title, terminal, clean(title)) << "set xlabel '" << ax.label << "'\n"
    << "set ylabel '" << ylabel << "'\n"
    << "set style fill transparent solid 0.18 noborder\n";
  if (normalised) {
    s << "set arrow from graph 0, first 1 to graph 1, first 1 nohead dt 3 lc rgb 'gray50'\n";
  }
  if (t.dynamic) {
    for (size_t k = 0; k < t.phase_seasons.size(); ++k) {
      const double x = k == 0 ? 0.0 : static_cast<double>(t.switch_ticks[k - 1]) / ax.scale;
      if (k > 0) {
        s << "set arrow from " << num(x) << ", graph 0 to " << num(x)
          << ", graph 1 nohead dt 2 lw 1.5 lc rgb 'gray30'\n";
      }
      s << "set label 'season " << t.phase_seasons[k] << "' at " << num(x)
        << ", graph 0.96 offset character 0.6, 0\n";
    }
  }
  s << "plot " << plot.str() << "\n";
  fig->name = name;
  fig->data = data.str();
  fig->script = s.str();
  return true;
}

bool tau_figure(const std::string& name, const std::string& scenario,
                const std::vector<const Run*>& rs, const std::string& terminal, Figure* fig,
                std::vector<std::string>* notes) {
  std::vector<Series> tau_series;
  std::array<std::vector<Series>, monitor::kTauBins> bins;
  uint64_t max_tick = 0;
  for (const Run* r : rs) {
    tau_series.push_back({r->ticks, r->mean_tau});
    for (int b = 0; b < monitor::kTauBins; ++b) {
      Series s{r->ticks, {}};
      for (const auto& f : r->tau_fraction) s.values.push_back(f[b]);
      bins[b].push_back(s);
    }
    if (!r->ticks.empty()) max_tick = std::max(max_tick, r->ticks.back());
  }
  const Band mean_tau = aggregate(tau_series);
  if (mean_tau.ticks.empty()) {
    notes->push_back(name + ": skipped: the self-adaptive seeds share no sample tick");
    return false;
  }
  std::array<Band, monitor::kTauBins> bands;
  for (int b = 0; b < monitor::kTauBins; ++b) bands[b] = aggregate(bins[b]);
  const Axis ax = time_axis(max_tick);
  const std::string title = scenario + ": tau in the self-adaptive runs (mean over " +
                            std::to_string(rs.size()) + " seeds)";
  std::ostringstream data;
  data << "# " << name << ": " << title << "\n"
       << "# columns: tick, then the cumulative fraction of robots whose latest evaluation had\n"
       << "# tau below each octave's upper end (";
  for (int b = 0; b < monitor::kTauBins; ++b) data << (b ? ", " : "") << bin_title(b);
  data << "), then the mean tau (NaN before any evaluation)\n";
  bool any_tau = false;
  for (size_t i = 0; i < mean_tau.ticks.size(); ++i) {
    data << mean_tau.ticks[i];
    double cum = 0.0;
    for (int b = 0; b < monitor::kTauBins; ++b) {
      cum += bands[b].mean[i];
      data << " " << num(cum);
    }
    const double mt = mean_tau.mean[i];
    any_tau = any_tau || mt > 0;
    data << " " << (mt > 0 ? num(mt) : "NaN") << "\n";
  }
  std::ostringstream s;
  s << preamble(name, title, terminal, clean(title)) << "set xlabel '" << ax.label << "'\n"
    << "set ylabel 'fraction of robots (tau of the latest evaluation)'\n"
    << "set yrange [0:1]\n"
    << "set ytics nomirror\n"
    << "set style fill solid 0.85 noborder\n";
  if (any_tau) {
    s << "set y2label 'mean tau (ticks, log scale)'\n"
      << "set logscale y2 2\n"
      << "set y2tics\n";
  }
  s << "plot ";
  for (int b = 0; b < monitor::kTauBins; ++b) {
    const std::string lower = b == 0 ? std::string("(0)") : std::to_string(b + 1);
    s << (b == 0 ? "'" + name + ".dat'" : ", \\\n     ''") << " using " << ax.x() << ":"
      << lower << ":" << (b + 2) << " with filledcurves fc rgb '" << kBinColours[b]
      << "' title '" << bin_title(b) << "'";
  }
  if (any_tau) {
    s << ", \\\n     '' using " << ax.x() << ":" << (monitor::kTauBins + 2)
      << " axes x1y2 with lines lw 3 lc rgb '#d62728' title 'mean tau (right axis)'";
  }
  s << "\n";
  fig->name = name;
  fig->data = data.str();
  fig->script = s.str();
  return true;
}

}  // namespace

std::vector<Figure> make_figures(const std::vector<Run>& runs, const Results& results,
                                 const std::string& terminal, std::vector<std::string>* notes) {
  std::vector<Figure> figs;
  const Grouped groups = group_runs(runs);
  std::map<int, double> sp;
  for (const auto& [s, p] : results.static_plateau) sp[s] = p.value;
  for (const auto& [scenario, rows] : groups) {
    const auto tit = std::find_if(results.scenarios.begin(), results.scenarios.end(),
                                  [&](const ScenarioTable& t) { return t.scenario == scenario; });
    if (tit == results.scenarios.end()) continue;
    const ScenarioTable& t = *tit;
    const std::string base = "fig_" + scenario;
    Figure f;
    if (band_figure(base, scenario + ": F_W per tau setting (mean over seeds, 95% CI)",
                    "F_W (smoothed swarm fitness)", rows, t, false, terminal, fitness_series, &f,
                    notes)) {
      figs.push_back(f);
    }
    if (t.dynamic) {
      std::string missing;
      for (int s : t.phase_seasons) {
        if (sp.count(s) == 0 || !(sp[s] > 0)) missing += " season" + std::to_string(s);
      }
      if (!missing.empty()) {
        notes->push_back(base + "_normalised skipped: no static plateau for" + missing +
                         " (no runs of that scenario in " + results.runs_root + ")");
      } else {
        auto norm = [&sp](const Run& r) {
          Series s;
          if (!normalised_series(r, sp, &s).empty()) s = Series{};  // a season not in the plan
          return s;
        };
        if (band_figure(base + "_normalised",
                        scenario + ": F_W / static plateau of the season (mean over seeds, 95% CI)",
                        "F_W / static plateau", rows, t, true, terminal, norm, &f, notes)) {
          figs.push_back(f);
        }
      }
    }
    for (const auto& [tau, rs] : rows) {
      if (tau == "adaptive" && tau_figure(base + "_tau", scenario, rs, terminal, &f, notes)) {
        figs.push_back(f);
      }
    }
  }
  return figs;
}

// ---------------------------------------------------------------- the tool

std::string find_program(const std::string& name) {
  if (name.find('/') != std::string::npos) return ::access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) dir = ".";
    const std::string p = (fs::path(dir) / name).string();
    if (::access(p.c_str(), X_OK) == 0 && fs::is_regular_file(p)) return p;
  }
  return "";
}

namespace {

// Runs argv in `cwd` with stdout and stderr appended to `log_path` (or
// discarded if empty); returns the exit status, or -1 if it did not exit.
int run_program(const std::vector<std::string>& args, const std::string& cwd,
                const std::string& log_path) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int out = log_path.empty()
                      ? ::open("/dev/null", O_WRONLY | O_CLOEXEC)
                      : ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  const pid_t pid = ::fork();
  if (pid < 0) {
    if (out >= 0) ::close(out);
    return -1;
  }
  if (pid == 0) {
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(126);
    const int null = ::open("/dev/null", O_RDONLY);
    if (null >= 0) ::dup2(null, 0);
    if (out >= 0) {
      ::dup2(out, 1);
      ::dup2(out, 2);
    }
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  if (out >= 0) ::close(out);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

int write_report(const ReportOptions& opt, std::ostream& log) {
  RunSet set = load_runs(opt.runs);
  if (set.runs.empty()) {
    log << "swarm_report: no runs found under " << opt.runs
        << " (expected <scenario>/tau-<label>/seed-<S>/summary.json)\n";
    for (const auto& n : set.notes) log << "  " << n << "\n";
    return 1;
  }
  std::error_code ec;
  fs::create_directories(opt.out, ec);
  if (ec) {
    log << "swarm_report: cannot create " << opt.out << ": " << ec.message() << "\n";
    return 1;
  }
  Results res = summarise(set.runs);
  res.runs_root = opt.runs;
  std::vector<std::string> notes = set.notes;
  notes.insert(notes.end(), res.notes.begin(), res.notes.end());

  // Figures: data and script always, the PNG if gnuplot works.
  std::string figure_note;
  const std::string gnuplot = find_program(opt.gnuplot);
  std::string terminal = "pngcairo";
  if (gnuplot.empty()) {
    figure_note = "Figures were skipped: gnuplot (" + opt.gnuplot +
                  ") was not found. Their data and scripts are in this folder: install gnuplot "
                  "and run `gnuplot fig_<name>.gp` here.";
  } else if (run_program({gnuplot, "-e", "set terminal pngcairo"}, "", "") != 0) {
    terminal = "png";
  }
  std::vector<std::string> fig_notes;
  const std::vector<Figure> figs = make_figures(set.runs, res, terminal, &fig_notes);
  std::vector<std::string> drawn;
  std::vector<std::string> failed;
  const std::string gp_log = (fs::path(opt.out) / "gnuplot.log").string();
  if (!gnuplot.empty()) fs::remove(gp_log, ec);
  for (const Figure& f : figs) {
    for (const auto& [ext, content] : {std::pair{".dat", &f.data}, {".gp", &f.script}}) {
      if (auto e = write_file_atomically(opt.out, f.name + ext, *content); !e.empty()) {
        log << "swarm_report: " << e << "\n";
        return 1;
      }
    }
    if (gnuplot.empty()) continue;
    const fs::path png = fs::path(opt.out) / (f.name + ".png");
    fs::remove(png, ec);
    const int rc = run_program({gnuplot, f.name + ".gp"}, opt.out, gp_log);
    if (rc == 0 && fs::is_regular_file(png) && fs::file_size(png, ec) > 0) {
      drawn.push_back(f.name);
    } else {
      failed.push_back(f.name);
    }
  }
  if (!failed.empty()) {
    std::string list;
    for (const auto& n : failed) {
      if (!list.empty()) list += ", ";
      list += n;
    }
    figure_note = "gnuplot failed on " + std::to_string(failed.size()) + " of " +
                  std::to_string(figs.size()) + " figures (" + list +
                  "); see gnuplot.log. Their data and scripts are in this folder.";
  }
  notes.insert(notes.end(), fig_notes.begin(), fig_notes.end());
  res.notes = notes;

  const std::string md = render_markdown(res, drawn, figure_note);
  const std::string csv = render_csv(res);
  for (const auto& [name, content] : {std::pair{"results.md", &md}, {"results.csv", &csv}}) {
    if (auto e = write_file_atomically(opt.out, name, *content); !e.empty()) {
      log << "swarm_report: " << e << "\n";
      return 1;
    }
  }
  for (const auto& n : notes) log << "swarm_report: note: " << n << "\n";
  if (!figure_note.empty()) log << "swarm_report: warning: " << figure_note << "\n";
  log << "swarm_report: " << res.runs << " runs (" << res.incomplete << " incomplete) in "
      << res.scenarios.size() << " scenarios; wrote " << (fs::path(opt.out) / "results.md").string()
      << ", results.csv and " << drawn.size() << " of " << figs.size() << " figures\n";
  return 0;
}

}  // namespace swarm::report
