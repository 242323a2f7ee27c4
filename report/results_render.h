#pragma once
// The report's numbers (report/results.h) as the files results.md (a table
// per scenario, linking its figures) and results.csv.

#include <string>
#include <vector>

#include "report/results.h"

namespace swarm::report {

// Figure names that exist as PNG (for links), by figure base name.
std::string render_markdown(const Results& r, const std::vector<std::string>& figures_drawn,
                            const std::string& figure_note);
std::string render_csv(const Results& r);

}  // namespace swarm::report
