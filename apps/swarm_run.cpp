// swarm_run: one experiment, the whole swarm in one process (docs/design.md, "What runs": in one process).
#include <iostream>

#include "util/flags.h"
#include "util/stop.h"
#include "experiment/experiment.h"
#include "launch/run_loop.h"

namespace {

constexpr const char* kUsage = R"(usage: swarm_run [--config FILE] [options]

Runs one experiment: a world, N robots evolving their controllers with
newscast gossip, and the monitor, all in this process, deterministic for a
given seed. Writes timeseries.csv, evaluations.csv (or .csv.zst), summary.json
and checkpoint.pb into the run folder. Ctrl-C stops cleanly (resumable).

  --config FILE     experiment file (protobuf text, idl/experiment.proto);
                    without one, the embedded defaults (docs/design.md: Defaults for what the paper leaves open)
  --tau T           'adaptive' or a fixed evaluation time in ticks, 1..1000000
                    (the paper's grid: 64..2048)
  --seed S          random seed
  --ticks N         run length in ticks (default 15000000)
  --robots N        swarm size (default 50)
  --seasons LIST    e.g. 2,1,3: seasons in succession, a third of the run each
  --out DIR         run folder (default runs/<name>/tau-<mode>/seed-<seed>)
  --evaluations M   rows of evaluations.csv: all, children (is_child = 1
                    only; the default) or none (no file)
  --compress C      evaluations.csv as none (plain, the default) or zstd
                    (evaluations.csv.zst, a frame per checkpoint)
  --view-every N    the arena every N ticks into view.pb.zst, for swarm_view
                    (default 0: none)
  --view-spans A-B,C-D  only the views of these ticks (e.g. the first and last
                    20000 ticks: 0-20000,14980000-15000000)
  --resume          continue a stopped run from its checkpoint
  --force           start over even if the run folder holds a run
  --quiet           no progress line
  --help            this text

Exit status: 0 done, 1 failed, 2 refused (bad input; nothing written),
130 stopped (resume with --resume).
)";

}  // namespace

int main(int argc, char** argv) {
  swarm::util::Flags flags(swarm::experiment::experiment_flag_names(), {"resume", "force", "quiet"});
  if (auto err = flags.parse(argc, argv); !err.empty()) {
    std::cerr << "swarm_run: " << err << "\n";
    return 2;
  }
  if (flags.help()) {
    std::cout << kUsage;
    return 0;
  }
  if (!flags.positional().empty()) {
    std::cerr << "swarm_run: unexpected argument '" << flags.positional()[0] << "' (see --help)\n";
    return 2;
  }

  const auto o = swarm::experiment::overrides_from(flags);
  swarm::experiment::Setup setup;
  const auto errors = swarm::experiment::load_setup(flags.get("config"), o, &setup);
  if (!errors.empty()) {
    std::cerr << swarm::experiment::to_string(errors);
    return 2;
  }

  swarm::util::install_stop_handlers();

  swarm::launch::RunOptions opt;
  opt.resume = flags.has("resume");
  opt.force = flags.has("force");
  opt.progress = !flags.has("quiet");
  return swarm::launch::run_experiment(setup, opt, swarm::util::stop_flag(), std::cerr);
}
