#pragma once
// The experiment grid of the paper (§4: scenario x tau setting x seed),
// planned: the lists it is made of, its runs and which of them still need
// running, and their swarm_run command lines (for a shell, GNU parallel or a
// SLURM array). Running them is sweep/sweep_run.h. Everything here is a
// function of its inputs so it can be tested; swarm_sweep.cpp is a thin main.
//
// Run folders (layout and state: monitor/run_folder.h):
// <out>/<scenario>/tau-<label>/seed-<S>/, label "adaptive" or "fixed-<tau>".

#include <cstdint>
#include <string>
#include <vector>

#include "util/flags.h"

namespace swarm::sweep {

// The paper's grid (§4).
inline const std::vector<std::string> kStaticScenarios = {"season1", "season2", "season3"};
inline const std::vector<std::string> kDynamicScenarios = {"dynamic123", "dynamic132",
                                                           "dynamic213", "dynamic231",
                                                           "dynamic312", "dynamic321"};
inline constexpr const char* kDefaultTaus = "64,128,256,512,1024,2048,adaptive";
inline constexpr const char* kDefaultSeeds = "1-30";

// "1-5", "1,2,7", "1-3,8,10-12": seeds in the order written, duplicates
// dropped. "" on success, else why `text` is not a seed list.
std::string parse_seeds(const std::string& text, std::vector<uint64_t>* out);

// Comma list of scenario names and the groups "static", "dynamic", "all",
// expanded in the order written, duplicates dropped. Names are not checked
// against files here (see check_scenarios).
std::string parse_scenarios(const std::string& text, std::vector<std::string>* out);

// Comma list of "adaptive" and positive integers (ticks), e.g. "64,adaptive".
std::string parse_taus(const std::string& text, std::vector<std::string>* out);

struct SweepDef {
  std::string out;                      // grid root
  std::vector<std::string> scenarios;
  std::vector<std::string> taus;        // as given to swarm_run --tau
  std::vector<uint64_t> seeds;
  uint64_t ticks = 0;                   // 0: the runner's default
  std::string evaluations;              // --evaluations for every run; "": the runner's
  std::string compress;                 // --compress for every run; "": the runner's
  int jobs = 1;                         // concurrent children
  std::string runner;                   // path to swarm_run
  std::string scenario_dir;             // holds <scenario>.txtpb
};

// "" if every scenario has a file <scenario_dir>/<scenario>.txtpb, else a
// message naming the missing ones and the directory looked in.
std::string check_scenarios(const SweepDef& def);

// Where to look for scenario files when --scenario-dir is not given, in
// order: ./launch/scenarios, <exe_dir>/../../launch/scenarios (a build folder
// inside the source tree), and <source>/launch/scenarios where <source> is
// the CMAKE_HOME_DIRECTORY recorded in <exe_dir>/../CMakeCache.txt (any build
// folder). Absolute, normalised paths; the last only if the cache says.
std::vector<std::string> scenario_dir_candidates(const std::string& exe_dir);

// The sweep's flags (apps/swarm_sweep.cpp) into `def`: paths made absolute,
// lists parsed, --evaluations and --compress checked here so that a typo is
// not 1,890 failed runs, the runner defaulting to swarm_run in `exe_dir` and
// the scenarios to the first candidate folder that exists. "" or the error,
// naming the flag.
std::string load_sweep_def(const util::Flags& flags, const std::string& exe_dir, SweepDef* def);

struct RunSpec {
  std::string scenario;
  std::string tau;    // as given to --tau
  uint64_t seed = 0;
  std::string dir;    // <out>/<scenario>/tau-<label>/seed-<S>
};

// Every run of the grid, in the order they are started: scenario, then tau,
// then seed, each in the order of its list.
std::vector<RunSpec> expand_grid(const SweepDef& def);

// The runner's argv for one run: fresh runs plainly, partial ones with --resume.
std::vector<std::string> build_command(const SweepDef& def, const RunSpec& run, bool resume);

// POSIX shell quoting: 'it'"'"'s' style; words made only of safe characters
// are left as they are.
std::string shell_quote(const std::string& word);
std::string shell_join(const std::vector<std::string>& argv);
// One line for a shell (or GNU parallel): creates the run folder and runs
// the command with stderr appended to <run dir>/run.log, as the sweep does.
std::string shell_line(const SweepDef& def, const RunSpec& run, bool resume);

// "<scenario> tau-<label> seed-<S>": how warnings and progress lines name a run.
std::string run_name(const RunSpec& r);

struct PendingRun {
  RunSpec spec;
  bool resume = false;
};

struct Plan {
  std::vector<PendingRun> pending;   // fresh and partial runs, in grid order
  int total = 0;
  int skipped = 0;                   // complete
  int resumed = 0;                   // partial
  std::vector<std::string> warnings; // e.g. complete with another tick count
};
Plan plan_sweep(const SweepDef& def);

// --print-commands: one shell line per pending run.
std::string print_commands(const SweepDef& def, const Plan& plan);
// --slurm: a batch script with #SBATCH --array=0-(n-1), one command per index.
std::string slurm_script(const SweepDef& def, const Plan& plan);
// "N runs in the grid: N complete (skipped), N to resume, N to start; J at
// a time; runner R": what a sweep is about to do.
std::string describe(const SweepDef& def, const Plan& plan);

}  // namespace swarm::sweep
