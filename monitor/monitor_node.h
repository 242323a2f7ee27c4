#pragma once
// The monitor as a bus participant: evaluation reports and world status in,
// metrics and run files out. Same class in one process and over DDS.

#include <cstdint>
#include <vector>

#include "common/bus.h"
#include "monitor/run_outputs.h"
#include "monitor/swarm_metrics.h"

namespace swarm::monitor {

class MonitorNode : public ReportHandler, public StatusHandler {
 public:
  // `out` may be null (no files: tests, benchmarks).
  MonitorNode(uint32_t robots, const MetricsDef& def, std::vector<SeasonPhase> phases,
              RunOutputs* out);

  void on_report(const EvaluationReport& r) override;
  void on_status(const WorldStatus& s) override;
  // The run is over after `ticks` world steps: no report with a later tick
  // can come, so the sample due at `ticks` (if any) is taken now.
  void finish(uint64_t ticks);

  const SwarmMetrics& metrics() const { return metrics_; }
  const WorldStatus& last_status() const { return last_status_; }

  SwarmMetrics::State state() const { return metrics_.state(); }
  void restore(const SwarmMetrics::State& s);

 private:
  void write_new_samples();

  SwarmMetrics metrics_;
  RunOutputs* out_;
  WorldStatus last_status_;
  size_t written_ = 0;  // samples already written to timeseries.csv
};

}  // namespace swarm::monitor
