#pragma once
// swarm_report's commands on one run's evaluations.csv (or .csv.zst):
// --tau-selection and --spread, their tables or CSV on `out`, --phylogeny
// a file; problems on `err` ("swarm_report: ..."). The exit status: 0
// printed or written, 1 the run folder, its files or the output cannot be
// read or written, 2 bad arguments.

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
// The run's genealogy in the ALife phylogeny standard (report/phylogeny.h)
// into `out_file` ("": RUN_DIR/phylogeny.csv), through out_file.tmp and a
// rename; mu and the swarm's size from RUN_DIR/summary.json. One line on
// `out`: the file, its rows, roots and children; warnings on `err`.
int phylogeny_command(const std::string& run_dir, const std::string& out_file, std::ostream& out,
                      std::ostream& err);

}  // namespace swarm::report
