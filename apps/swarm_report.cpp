// swarm_report: tables and figures (paper Fig. 3 and 4) from a grid of run
// folders written by swarm_sweep / swarm_run.
#include <iostream>

#include "report/report.h"
#include "report/run_commands.h"
#include "util/flags.h"

namespace {

constexpr const char* kUsage = R"(usage: swarm_report --runs DIR --out DIR [--gnuplot PROGRAM]
       swarm_report --tau-selection RUN_DIR [--bin-ticks N]
       swarm_report --spread RUN_DIR [--every-ticks N] [--bin-ticks N] [--robots N] [--csv]
       swarm_report --phylogeny RUN_DIR [--out FILE]

Reads every run folder DIR/<scenario>/tau-<label>/seed-<S>/ that has a
summary.json (incomplete runs are used as far as they got, and listed) and
writes into --out:
  results.md    per scenario: a table of runs, plateau and convergence time
                (mean over seeds +- 95% CI half-width) per tau setting and,
                for dynamic scenarios, the per-season plateau normalised by
                the static plateau of that season; links the figures
  results.csv   the same numbers
  fig_<scenario>.png             F_W over time per tau setting, mean over
                                 seeds with a 95% confidence band (Fig. 3)
  fig_<scenario>_normalised.png  dynamic scenarios: F_W divided by the
                                 static plateau of each season (Fig. 4);
                                 needs runs of season1..3 in DIR
  fig_<scenario>_tau.png         self-adaptive runs: the share of robots per
                                 tau octave over time, and the mean tau
  fig_*.dat, fig_*.gp            the figures' data and gnuplot scripts
                                 (re-plot: cd OUT && gnuplot fig_x.gp)
Figures need gnuplot; without it the tables are still written (exit 0).

  --runs DIR         grid root written by swarm_sweep (required)
  --out DIR          output folder (required; created if missing)
  --gnuplot PROGRAM  gnuplot executable (default: gnuplot in PATH)
  --help             this text

--tau-selection RUN_DIR prints, per bin of --bin-ticks (default 500000), the
geometric-mean tau of the genomes evaluated in the bin (the pool), of the
parents that tournaments picked and of the children, and parents - pool in
octaves (< 0: selection favours short evaluations). It reads the run's
evaluations.csv (or .csv.zst), which must hold every evaluation (output
evaluations "all").

--spread RUN_DIR follows lineages: a founder (the first child evaluated at or
after each multiple of --every-ticks, default 10000) reaches a robot when a
child descending from it is evaluated there. Prints, per bin of --bin-ticks
(default 500000) of the founders' ticks, the share of founders whose lineage
reached 50% and 90% of the robots (--robots, default: from the file) and the
median and largest ticks it took; with --csv instead one line per founder:
tick,robot,genome_id,reached,ticks_to_50,ticks_to_90 (empty: never). Needs the
run's child rows (output evaluations "children", the default, or "all").

--phylogeny RUN_DIR writes the run's genealogy as the ALife phylogeny standard's
CSV to --out (default RUN_DIR/phylogeny.csv), one row per genome: id,
ancestor_list ("[a,b]", or [a] when both parents are a), origin_time (the
tick its evaluation began: tick - tau; 0 for initial genomes), an empty
destruction_time (the file cannot tell when a genome left every population
and cache), robot, tau and fitness of its first evaluation. Roots, [none]:
the robots x mu initial genomes (from summary.json). A parent without a row
that is no initial genome (lost rows) gets [none] and an empty origin_time,
with a warning on stderr. Needs the child rows (output "children" or "all").

Exit status: 0 report written, 1 no runs found, a run's file unreadable or
malformed, or output not writable, 2 bad arguments. Formulas: docs/tools.md.
)";

}  // namespace

int main(int argc, char** argv) {
  swarm::util::Flags flags({"runs", "out", "gnuplot", "tau-selection", "bin-ticks", "spread", "every-ticks", "robots",
                            "phylogeny"}, {"csv"});
  if (auto err = flags.parse(argc, argv); !err.empty()) {
    std::cerr << "swarm_report: " << err << "\n";
    return 2;
  }
  if (flags.help()) {
    std::cout << kUsage;
    return 0;
  }
  if (!flags.positional().empty()) {
    std::cerr << "swarm_report: unexpected argument '" << flags.positional()[0]
              << "' (see --help)\n";
    return 2;
  }
  if (flags.has("tau-selection")) {
    return swarm::report::tau_selection_command(flags.get("tau-selection"), flags.get("bin-ticks", "500000"),
                                                std::cout, std::cerr);
  }
  if (flags.has("spread")) return swarm::report::spread_command(flags.get("spread"), flags, std::cout, std::cerr);
  if (flags.has("phylogeny")) {
    return swarm::report::phylogeny_command(flags.get("phylogeny"), flags.get("out", ""), std::cout, std::cerr);
  }
  if (!flags.has("runs") || !flags.has("out")) {
    std::cerr << "swarm_report: --runs DIR and --out DIR are required (see --help)\n";
    return 2;
  }
  swarm::report::ReportOptions opt;
  opt.runs = flags.get("runs");
  opt.out = flags.get("out");
  opt.gnuplot = flags.get("gnuplot", "gnuplot");
  return swarm::report::write_report(opt, std::cerr);
}
