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

// What a monitor of this run that died left in the run folder.
struct FoundCheckpoint {
  bool found = false;  // false: none there, start afresh
  MonitorNode::ResumeState state;
  OutputOffsets at;
};
// Reads <dir>/kMonitorCheckpointFile if there. "" when there is none or it
// fits `experiment` and `robots`; else why not (naming the file), with
// *exit_code 2 when it was made with another experiment (bad input) and 1
// when it cannot be read.
std::string find_monitor_checkpoint(const std::string& dir, const proto::Experiment& experiment,
                                    size_t robots, FoundCheckpoint* out, int* exit_code);
// Writes the checkpoint into `dir` atomically: "" or why not.
std::string write_monitor_checkpoint(const std::string& dir, const proto::Experiment& experiment,
                                     const MonitorNode::ResumeState& s, const OutputOffsets& at);

}  // namespace swarm::monitor
