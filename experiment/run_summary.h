#pragma once
// summary.json's content (idl/summary.proto) for one run of an experiment:
// what was asked (the Setup), what the monitor measured, what the radio's
// faults did. The one-process runner and the distributed monitor both
// write it.

#include <cstdint>

#include "core/fault_counters.h"
#include "experiment/experiment.h"
#include "monitor/swarm_metrics.h"
#include "summary.pb.h"

namespace swarm::experiment {

// The revision this binary was built from ("unknown" outside git).
const char* git_revision();

// summary.json's content, for the one-process runner and the DDS monitor.
proto::RunSummary make_summary(const Setup& s, const monitor::SwarmMetrics& m, uint64_t ticks_done,
                               double wall, double tps, uint64_t plants, uint64_t collisions);
// What the injected radio faults did (one FaultyRadio's counts, or the
// distributed robots' summed), into summary.json's radio_faults.
void set_radio_faults(const FaultCounters& c, proto::RunSummary* sum);

}  // namespace swarm::experiment
