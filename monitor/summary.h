#pragma once
// summary.json of one run (idl/summary.proto as JSON): config echo, seed,
// plateau and convergence for the whole run and per season, throughput, git
// revision. Written by the runner, read back by the report tool.

#include <string>

#include "monitor/swarm_metrics.h"
#include "summary.pb.h"

namespace swarm::monitor {

void fill_phase(const PhaseResult& r, proto::PhaseSummary* out);
std::string to_json(const proto::RunSummary& s);
// "" on success, else why `json` is not a summary.
std::string from_json(const std::string& json, proto::RunSummary* out);

}  // namespace swarm::monitor
