#pragma once
// The report's figures as gnuplot data and scripts, per scenario: F_W over
// time per tau setting as mean over seeds with a 95% confidence band (the
// paper's Fig. 3), dynamic scenarios normalised per season by the static
// plateau (Fig. 4), and the distribution of tau in self-adaptive runs.

#include <string>
#include <vector>

#include "report/results.h"
#include "report/run_set.h"

namespace swarm::report {

struct Figure {
  std::string name;    // base name: fig_<scenario>[_normalised|_tau]
  std::string data;    // contents of <name>.dat
  std::string script;  // contents of <name>.gp (writes <name>.png)
};

// `terminal`: "pngcairo" or "png".
std::vector<Figure> make_figures(const std::vector<Run>& runs, const Results& results,
                                 const std::string& terminal, std::vector<std::string>* notes);

}  // namespace swarm::report
