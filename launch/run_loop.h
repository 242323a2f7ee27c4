#pragma once
// Running one experiment in one process from start (or from its last
// checkpoint) to the end: progress line, periodic checkpoints, clean stop on
// request (Ctrl-C), summary.json at the end. The main is a thin shell on this.

#include <atomic>
#include <cstdint>
#include <iosfwd>
#include <string>

#include "experiment/experiment.h"
#include "monitor/swarm_metrics.h"
#include "summary.pb.h"

namespace swarm::launch {

struct RunOptions {
  bool resume = false;   // continue from <out>/checkpoint.pb
  bool force = false;    // start over even if <out> holds a run
  bool progress = true;  // the progress line on `log`
  double progress_seconds = 1.0;
  // Behave as if stopped on request when this tick is reached (0 = never):
  // for tests of stop-and-resume, and --stop-at.
  uint64_t stop_at_tick = 0;
};

enum RunExit : int {
  kRunComplete = 0,
  kRunFailed = 1,
  kRunRefused = 2,    // bad input: nothing was written
  kRunStopped = 130,  // stopped on request; checkpoint written, resumable
};

// `stop` is polled between ticks (a signal handler sets it).
RunExit run_experiment(const experiment::Setup& setup, const RunOptions& opt, const std::atomic<bool>& stop,
                       std::ostream& log);

}  // namespace swarm::launch
