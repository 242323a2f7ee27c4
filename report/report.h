#pragma once
// The report over a grid of run folders (paper §4, docs/design.md, "Measuring"): per
// scenario, F_W over time per tau setting as mean over seeds with a 95%
// confidence band (the paper's Fig. 3), dynamic scenarios normalised per
// season by the static plateau (Fig. 4), the distribution of tau in
// self-adaptive runs, and a table of plateau and convergence time.
// swarm_report.cpp is a thin main over write_report().
//
// The pieces: report/csv_table.h and report/run_set.h (reading the
// run folders), report/statistics.h, report/results.h (the numbers),
// report/results_render.h (results.md, results.csv) and
// report/gnuplot_figures.h (the figures).

#include <iosfwd>
#include <string>

namespace swarm::report {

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
