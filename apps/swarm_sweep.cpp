// swarm_sweep: the paper's grid (scenario x tau x seed) as swarm_run child
// processes, a few at a time; skips complete runs, resumes partial ones.
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "util/flags.h"
#include "util/stop.h"
#include "sweep/sweep_plan.h"
#include "sweep/sweep_run.h"

namespace {
namespace fs = std::filesystem;

constexpr const char* kUsage = R"(usage: swarm_sweep --out DIR [options]

Runs the experiment grid scenario x tau x seed (paper section 4) as swarm_run
child processes, at most --jobs at a time, into
  DIR/<scenario>/tau-<adaptive|fixed-T>/seed-<S>/
Complete runs are skipped, partial ones (checkpoint.pb, not complete) are
resumed with --resume, the others start fresh. Each child's output goes to
<run dir>/run.log. Runs start in grid order: scenario, tau, seed.
Ctrl-C / SIGTERM: the running children are told to stop (they checkpoint),
and the same command resumes the sweep later.

  --out DIR           grid root (required)
  --scenarios LIST    comma list of names and the groups static (season1-3),
                      dynamic (the 6 permutations) and all (default: all)
  --taus LIST         fixed evaluation times and/or adaptive
                      (default: 64,128,256,512,1024,2048,adaptive)
  --seeds LIST        ranges and/or single seeds, e.g. 1-5 or 1,2,7 or 1-3,9
                      (default: 1-30, the paper's 30 trials)
  --ticks N           run length passed to swarm_run (default: swarm_run's,
                      15000000 as in the paper)
  --evaluations M     passed to swarm_run: rows of evaluations.csv, all,
                      children or none (default: swarm_run's, children)
  --compress C        passed to swarm_run: none or zstd (default: swarm_run's,
                      none; zstd makes evaluations.csv about 4x smaller)
  --jobs J            concurrent runs (default: number of online CPUs)
  --runner PATH       the swarm_run executable (default: swarm_run next to
                      this executable)
  --scenario-dir DIR  where <scenario>.txtpb files are (default: the first
                      that exists of ./launch/scenarios,
                      <this executable's dir>/../../launch/scenarios and
                      <source dir>/launch/scenarios, the source dir read
                      from the build folder's CMakeCache.txt)
  --print-commands    print one shell command per pending run (for GNU
                      parallel) and run nothing
  --slurm             print a SLURM array job script for the pending runs
                      and run nothing
  --help              this text

Exit status: 0 all runs done or skipped, 1 some run failed, 2 bad arguments,
130 stopped by Ctrl-C / SIGTERM (resumable).
)";

fs::path exe_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : exe.parent_path();
}

int refuse(const std::string& why) {
  std::cerr << "swarm_sweep: " << why << "\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace swarm::sweep;
  swarm::util::Flags flags({"out", "scenarios", "taus", "seeds", "ticks", "evaluations", "compress",
                      "jobs", "runner", "scenario-dir"},
                     {"print-commands", "slurm"});
  if (auto err = flags.parse(argc, argv); !err.empty()) return refuse(err);
  if (flags.help()) {
    std::cout << kUsage;
    return 0;
  }
  if (!flags.positional().empty()) {
    return refuse("unexpected argument '" + flags.positional()[0] + "' (see --help)");
  }
  if (!flags.has("out")) return refuse("--out DIR is required (see --help)");
  if (flags.has("print-commands") && flags.has("slurm")) {
    return refuse("--print-commands and --slurm exclude each other");
  }

  SweepDef def;
  if (auto e = load_sweep_def(flags, exe_dir().string(), &def); !e.empty()) return refuse(e);
  const bool dry = flags.has("print-commands") || flags.has("slurm");
  if (::access(def.runner.c_str(), X_OK) != 0) {
    const std::string why = "runner " + def.runner + " is not an executable file (see --runner)";
    if (!dry) return refuse(why);
    std::cerr << "swarm_sweep: warning: " << why << "\n";
  }

  const Plan plan = plan_sweep(def);
  for (const auto& w : plan.warnings) std::cerr << "swarm_sweep: warning: " << w << "\n";
  if (flags.has("print-commands")) {
    std::cout << print_commands(def, plan);
    return 0;
  }
  if (flags.has("slurm")) {
    if (plan.pending.empty()) std::cerr << "swarm_sweep: nothing pending: every run is complete\n";
    std::cout << slurm_script(def, plan);
    return 0;
  }

  swarm::util::install_stop_handlers();

  std::cout << "swarm_sweep: " << describe(def, plan) << std::endl;
  std::vector<std::string> args(argv, argv + argc);
  const SweepResult r = run_sweep(def, plan, swarm::util::stop_flag(), std::cout, shell_join(args));
  return r.exit_status();
}
