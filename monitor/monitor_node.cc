#include "monitor/monitor_node.h"

namespace swarm::monitor {

MonitorNode::MonitorNode(uint32_t robots, const MetricsDef& def, std::vector<SeasonPhase> phases,
                         RunOutputs* out)
    : metrics_(robots, def, std::move(phases)), out_(out) {}

void MonitorNode::on_report(const EvaluationReport& r) {
  metrics_.on_report(r);
  if (out_) out_->write_evaluation(r);
  write_new_samples();
}

void MonitorNode::on_status(const WorldStatus& s) {
  last_status_ = s;
  metrics_.on_status(s);
  metrics_.advance_to(s.tick);
  write_new_samples();
}

void MonitorNode::finish(uint64_t ticks) {
  metrics_.advance_to(ticks);
  write_new_samples();
}

void MonitorNode::write_new_samples() {
  const auto& samples = metrics_.samples();
  for (; written_ < samples.size(); ++written_) {
    if (out_) out_->write_sample(samples[written_]);
  }
}

void MonitorNode::restore(const SwarmMetrics::State& s) {
  metrics_.restore(s);
  written_ = metrics_.samples().size();
}

}  // namespace swarm::monitor
