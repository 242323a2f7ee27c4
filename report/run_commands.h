#pragma once
// swarm_report's commands on one run's evaluations.csv (or .csv.zst):
// --tau-selection and --spread, their tables or CSV on `out`, problems on
// `err` ("swarm_report: ..."). The exit status: 0 printed, 1 the file
// cannot be read, 2 bad arguments.

#include <iosfwd>
#include <string>

#include "util/flags.h"

namespace swarm::report {

// Per bin of `bin_text` ticks: the geometric-mean tau of the pool, the
// parents and the children (report/lineage.h).
int tau_selection_command(const std::string& run_dir, const std::string& bin_text, std::ostream& out,
                          std::ostream& err);
// How fast lineages cross the swarm (report/spread.h): --every-ticks,
// --bin-ticks, --robots and --csv from `flags`.
int spread_command(const std::string& run_dir, const util::Flags& flags, std::ostream& out, std::ostream& err);

}  // namespace swarm::report
