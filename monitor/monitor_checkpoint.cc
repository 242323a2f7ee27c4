#include "monitor/monitor_checkpoint.h"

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

}  // namespace swarm::monitor
