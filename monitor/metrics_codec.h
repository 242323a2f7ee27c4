#pragma once
// SwarmMetrics::State <-> proto::MonitorState: the monitor's part of the
// one-process runner's checkpoint (idl/checkpoint.proto).

#include <cstddef>
#include <string>

#include "checkpoint.pb.h"
#include "monitor/swarm_metrics.h"

namespace swarm::monitor {

void save_metrics(const SwarmMetrics::State& s, proto::MonitorState* out);
// "" on success; else why `in` does not fit a swarm of `robots`.
std::string load_metrics(const proto::MonitorState& in, size_t robots, SwarmMetrics::State* s);

}  // namespace swarm::monitor
