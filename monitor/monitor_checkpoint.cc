#include "monitor/monitor_checkpoint.h"

#include <google/protobuf/util/message_differencer.h>

#include <filesystem>

#include "util/file_io.h"
#include "monitor/metrics_codec.h"

namespace swarm::monitor {

void save_monitor_checkpoint(const MonitorNode::ResumeState& s, const OutputOffsets& at,
                             proto::MonitorCheckpoint* out) {
  save_metrics(s.metrics, out->mutable_metrics());
  out->mutable_next_tick()->Assign(s.next_tick.begin(), s.next_tick.end());
  out->set_released(s.released);
  out->set_taken_tick(s.taken_tick);
  out->set_any_taken(s.any_taken);
  out->set_timeseries_offset(at.timeseries);
  out->set_evaluations_offset(at.evaluations);
}

std::string load_monitor_checkpoint(const proto::MonitorCheckpoint& in, size_t robots,
                                    MonitorNode::ResumeState* s, OutputOffsets* at) {
  if (static_cast<size_t>(in.next_tick_size()) != robots) {
    return "the checkpoint is of a swarm of " + std::to_string(in.next_tick_size()) + " robots, not " +
           std::to_string(robots);
  }
  if (auto why = load_metrics(in.metrics(), robots, &s->metrics); !why.empty()) return why;
  s->next_tick.assign(in.next_tick().begin(), in.next_tick().end());
  s->released = in.released();
  s->taken_tick = in.taken_tick();
  s->any_taken = in.any_taken();
  at->timeseries = in.timeseries_offset();
  at->evaluations = in.evaluations_offset();
  return "";
}

std::string find_monitor_checkpoint(const std::string& dir, const proto::Experiment& experiment,
                                    size_t robots, FoundCheckpoint* out, int* exit_code) {
  const std::string path = dir + "/" + kMonitorCheckpointFile;
  *out = FoundCheckpoint{};
  *exit_code = 1;
  if (!std::filesystem::exists(path)) return "";
  std::string bytes;
  proto::MonitorCheckpoint cp;
  if (auto why = util::read_checked_file(path, &bytes); !why.empty()) return why;
  if (!cp.ParseFromString(bytes)) {
    return path + ": cannot read the checkpoint (delete it to start over)";
  }
  if (!google::protobuf::util::MessageDifferencer::Equals(cp.experiment(), experiment)) {
    *exit_code = 2;
    return path + ": made with another experiment setup; start with the same config and flags, "
                  "or delete it to start over";
  }
  if (auto why = load_monitor_checkpoint(cp, robots, &out->state, &out->at); !why.empty()) {
    return path + ": " + why;
  }
  out->found = true;
  return "";
}

std::string write_monitor_checkpoint(const std::string& dir, const proto::Experiment& experiment,
                                     const MonitorNode::ResumeState& s, const OutputOffsets& at) {
  proto::MonitorCheckpoint cp;
  *cp.mutable_experiment() = experiment;
  save_monitor_checkpoint(s, at, &cp);
  return util::write_checked_file_atomically(dir, kMonitorCheckpointFile, cp.SerializeAsString());
}

}  // namespace swarm::monitor
