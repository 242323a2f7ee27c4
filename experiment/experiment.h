#pragma once
// From an experiment file (idl/experiment.proto) to the Def structs of the
// world, the robots, the radio and the monitor. Absent fields keep the Def
// structs' defaults (docs/design.md, "Defaults for what the paper leaves open"), so defaults live in one place; checks
// that need those defaults (tau_min <= tau_max when only one is given, the
// arena fitting the robots) happen here and still name file, line and field.

#include <cstdint>
#include <string>
#include <vector>

#include "experiment/config.h"
#include "core/radio_faults.h"
#include "util/flags.h"
#include "core/crash_plan.h"
#include "monitor/monitor_node.h"
#include "monitor/run_outputs.h"
#include "monitor/swarm_metrics.h"
#include "robot_node/robot_def.h"
#include "world_server/world_def.h"

namespace swarm::experiment {

struct Setup {
  std::string name = "default";
  uint64_t seed = 1;
  uint64_t ticks = 15'000'000;   // paper §3.3
  world::WorldDef world;
  robot::RobotDef robot;
  bool gossip = true;
  FaultDef faults;
  std::vector<CrashDef> crashes;  // robots killed mid-run (core/crash_plan.h)
  monitor::MetricsDef metrics;
  std::string out_dir;           // default: runs/<name>/tau-<mode>/seed-<seed>
  uint64_t checkpoint_every = 1'000'000;
  monitor::OutputDef outputs;    // which evaluation rows, compressed or not
};

// Command-line overrides, applied on top of the file.
struct Overrides {
  std::string tau;      // "adaptive" or a whole number of ticks
  std::string seed;
  std::string ticks;
  std::string robots;
  std::string seasons;  // e.g. "2,1,3"
  std::string out;
  std::string evaluations;  // all | children | none
  std::string compress;     // none | zstd
  std::string view_every;   // ticks between views, 0: none
  std::string view_spans;   // "A-B,C-D": only the views of these ticks
};

// The experiment flags every program takes (--config and the overrides):
// names, for swarm::util::Flags, and loading a Setup from them.
std::vector<std::string> experiment_flag_names();
Overrides overrides_from(const util::Flags& flags);
std::vector<ConfigError> load_setup(const std::string& config_path, const Overrides& o,
                                    Setup* out);

// Applies `o` to f's experiment; errors name the flag.
std::vector<ConfigError> apply_overrides(const Overrides& o, ExperimentFile* f);

// Fills `out` from the (parsed, range-checked) file. Empty result = usable.
std::vector<ConfigError> make_setup(const ExperimentFile& f, Setup* out);

// "adaptive" or "fixed-<tau>": how runs are told apart in folder names.
std::string tau_label(const robot::EvolutionDef& e);

// The setup written back as an experiment with every field set: echoed in
// summary.json and stored in checkpoints.
proto::Experiment effective_experiment(const Setup& s);

// What the monitor lets through as an honest evaluation report under `s`:
// its tau range (or fixed tau) and the fitness that its plants allow.
monitor::ReportLimits report_limits(const Setup& s);

}  // namespace swarm::experiment
