#pragma once
// Running a planned sweep (sweep/sweep_plan.h): the pending runs as many
// swarm_run child processes, a few at a time, stopped cleanly on request.

#include <atomic>
#include <iosfwd>
#include <string>

#include "sweep/sweep_plan.h"

namespace swarm::sweep {

struct SweepResult {
  int done = 0;
  int failed = 0;
  int stopped = 0;   // interrupted on request, resumable
  bool interrupted = false;  // `stop` was set
  // 130 if stopped on request, else 1 if any run failed, else 0.
  int exit_status() const { return interrupted ? 130 : failed > 0 ? 1 : 0; }
};

// Runs `plan.pending` with at most def.jobs children at once (fork/exec; each
// child's stdout and stderr appended to <run dir>/run.log), writing one line
// per finished run to `progress`. When `stop` becomes true: no new runs start,
// SIGTERM goes to every running child, and this waits for all of them (they
// checkpoint). Children get SIGTERM if this process dies (PR_SET_PDEATHSIG),
// so none is left orphaned. `resume_hint` is the command to print on stop.
SweepResult run_sweep(const SweepDef& def, const Plan& plan, const std::atomic<bool>& stop,
                      std::ostream& progress, const std::string& resume_hint = "");

}  // namespace swarm::sweep
