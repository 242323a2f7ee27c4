#pragma once
// The DDS monitor's checkpoint (proto::MonitorCheckpoint, in the run folder
// as kMonitorCheckpointFile): the MonitorNode's resume state and the run
// files' offsets at the same moment. The monitor writes it each second,
// after flushing the files, so that a monitor killed at any point loses at
// most the last second, cut at a row boundary, and a monitor started again
// continues: the files are truncated to the offsets, and the robots replay
// their recent reports (docs/distributed.md, "A monitor that dies").

#include <string>

#include "checkpoint.pb.h"
#include "monitor/monitor_node.h"
#include "monitor/run_outputs.h"

namespace swarm::monitor {

inline constexpr const char* kMonitorCheckpointFile = "monitor_checkpoint.pb";

void save_monitor_checkpoint(const MonitorNode::ResumeState& s, const OutputOffsets& at,
                             proto::MonitorCheckpoint* out);
// "" on success; else why `in` does not fit a swarm of `robots`.
std::string load_monitor_checkpoint(const proto::MonitorCheckpoint& in, size_t robots,
                                    MonitorNode::ResumeState* s, OutputOffsets* at);

}  // namespace swarm::monitor
