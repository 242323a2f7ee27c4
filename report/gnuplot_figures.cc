#include "report/gnuplot_figures.h"

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <sstream>

#include "report/report_numbers.h"
#include "monitor/run_folder.h"
#include "report/statistics.h"

namespace swarm::report {
namespace {

// One colour per tau setting, the same in every figure.
std::string tau_colour(const std::string& label) {
  static const std::map<uint64_t, std::string> fixed = {
      {64, "#e41a1c"},  {128, "#ff7f00"},  {256, "#4daf4a"},
      {512, "#377eb8"}, {1024, "#984ea3"}, {2048, "#a65628"}};
  if (label == "adaptive") return "#000000";
  const auto it = fixed.find(monitor::fixed_tau_of_label(label));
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

}  // namespace swarm::report
