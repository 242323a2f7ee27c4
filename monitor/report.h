#pragma once
// The report over a grid of run folders (paper §4, DESIGN.md §6): per
// scenario, F_W over time per tau setting as mean over seeds with a 95%
// confidence band (the paper's Fig. 3), dynamic scenarios normalised per
// season by the static plateau (Fig. 4), the distribution of tau in
// self-adaptive runs, and a table of plateau and convergence time.
// swarm_report.cpp is a thin main over write_report().
//
// Statistics (docs/tools.md): for n values x_i,
//   mean = sum x_i / n,  sd = sqrt(sum (x_i - mean)^2 / (n - 1)),
//   95% CI = mean +- t_{0.975, n-1} * sd / sqrt(n)   (no CI for n < 2),
// t from a table for n-1 = 1..30, 1.96 beyond.

#include <array>
#include <cstdint>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "monitor/swarm_metrics.h"
#include "summary.pb.h"

namespace swarm::report {

// ---------------------------------------------------------------- CSV

// A numeric CSV file: one header line, then rows of numbers.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::vector<int> lines;  // the 1-based file line of each row
  // A last line without its newline that did not parse (a run killed while
  // writing it) is dropped rather than refused.
  bool dropped_partial_last_line = false;
  int column(const std::string& name) const;  // -1 if absent
};

// "" on success, else "<file>:<line>: <what is wrong>". Every row must have
// as many fields as the header, each a number.
std::string parse_csv(const std::string& text, const std::string& file, CsvTable* out);
// Reads `path` or, if only that exists, `path`.zst (common/line_reader.h);
// errors name the file actually read.
std::string read_csv(const std::string& path, CsvTable* out);

// ---------------------------------------------------------------- statistics

// t_{0.975, df}: the two-sided 95% quantile of Student's t; 1.96 for df > 30.
// REQUIRES: df >= 1.
double student_t975(int df);

struct MeanCi {
  int n = 0;
  double mean = 0.0;
  double sd = 0.0;          // sample standard deviation (n - 1); 0 if n < 2
  double half_width = 0.0;  // t_{0.975,n-1} * sd / sqrt(n); 0 if n < 2
  bool has_ci() const { return n >= 2; }
};
MeanCi mean_ci(const std::vector<double>& xs);

// One seed's values over time; ticks strictly increasing.
struct Series {
  std::vector<uint64_t> ticks;
  std::vector<double> values;
};

// Mean and 95% CI half-width at every tick that all seeds share (seeds of an
// incomplete run are shorter: the band stops where the shortest does).
struct Band {
  int n = 0;  // seeds
  std::vector<uint64_t> ticks;
  std::vector<double> mean;
  std::vector<double> half_width;
};
Band aggregate(const std::vector<Series>& seeds);

// ---------------------------------------------------------------- runs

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

// Display order: season1..3 before the others, then by name; fixed tau
// ascending, then adaptive.
bool scenario_before(const std::string& a, const std::string& b);
bool tau_before(const std::string& a, const std::string& b);

Series fitness_series(const Run& run);
// F_W at each sample divided by the static plateau of that sample's season.
// "" on success, else which season has no static plateau.
std::string normalised_series(const Run& run, const std::map<int, double>& static_plateau,
                              Series* out);

// ---------------------------------------------------------------- tables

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

// Figure names that exist as PNG (for links), by figure base name.
std::string render_markdown(const Results& r, const std::vector<std::string>& figures_drawn,
                            const std::string& figure_note);
std::string render_csv(const Results& r);

// ---------------------------------------------------------------- figures

struct Figure {
  std::string name;    // base name: fig_<scenario>[_normalised|_tau]
  std::string data;    // contents of <name>.dat
  std::string script;  // contents of <name>.gp (writes <name>.png)
};

// `terminal`: "pngcairo" or "png".
std::vector<Figure> make_figures(const std::vector<Run>& runs, const Results& results,
                                 const std::string& terminal, std::vector<std::string>* notes);

// ---------------------------------------------------------------- the tool

struct ReportOptions {
  std::string runs;                // grid root
  std::string out;                 // output folder
  std::string gnuplot = "gnuplot"; // name (searched in PATH) or path
};

// Writes results.md, results.csv, the figures' .dat/.gp files and (if gnuplot
// works) their .png into opt.out, logging what it did to `log`.
// Returns 0 (also when figures were skipped: the table is the main output),
// 1 if no runs were found or the output cannot be written.
int write_report(const ReportOptions& opt, std::ostream& log);

// The full path of `name` in PATH (or `name` itself if it has a '/'), "" if
// there is no such executable.
std::string find_program(const std::string& name);

}  // namespace swarm::report
