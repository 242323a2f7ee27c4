#pragma once
// The monitor of the distributed swarm as a process, over any NodeLink
// (core/node_link.h): dds::DdsBus in the monitor program, a MemoryNet's link
// in tests. It takes the robots' evaluation reports and the world's
// statuses into a MonitorNode that writes the same run files as the
// one-process run, checkpoints each second (files flushed first, then the
// state that matches them: monitor/monitor_checkpoint.h), takes ticks whose
// reports do not all come, keeps a live line, and at the end writes
// summary.json and says its line. Started again on a run folder that holds
// a checkpoint of the same experiment, it truncates the files to the
// checkpoint and goes on: the robots replay their recent reports to it.

#include <atomic>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "checkpoint.pb.h"
#include "core/fault_counters.h"
#include "core/node_link.h"
#include "core/season.h"
#include "monitor/monitor_node.h"
#include "monitor/run_outputs.h"
#include "monitor/swarm_metrics.h"
#include "summary.pb.h"
#include "util/progress_line.h"

namespace swarm::monitor {

struct MonitorProcessDef {
  uint32_t robots = 50;
  uint64_t ticks = 0;                  // the run's length
  MetricsDef metrics;
  std::vector<SeasonPhase> phases;     // the world's season schedule
  OutputDef outputs;
  std::string out_dir;                 // the run folder
  proto::Experiment experiment;        // what a checkpoint must have been made with
  ReportLimits limits;                 // what an honest report holds
  bool faults = false;                 // the experiment injects radio faults
  double wait_reports_s = 2;           // a tick waits this long for its reports
  double idle_s = 30;                  // no status for this long: the world is gone
  double start_s = 300;                // for the world's first status
};

// What the run gave, for summary.json (experiment::make_summary).
struct MonitorResult {
  const SwarmMetrics* metrics = nullptr;
  uint64_t ticks_done = 0;
  double wall_s = 0;
  uint64_t plants_eaten = 0, collisions = 0;
  const FaultCounters* faults = nullptr;  // the robots' fault wrappers, summed; null: none
};

class MonitorProcess {
 public:
  // summary.json's content from the run's result (the program's is
  // experiment::make_summary, which knows the experiment's Setup).
  using Summarize = std::function<proto::RunSummary(const MonitorResult&)>;
  MonitorProcess(const MonitorProcessDef& def, Summarize summarize, const std::atomic<bool>& stop, std::ostream& err);

  // Before the link (the program makes its DDS participant after this):
  // finds the checkpoint a monitor of this run left, opens the run files
  // (truncated to it) and resumes. From here on, ticks further ahead than
  // the swarm can have stepped by `now_s` are refused (core/tick_bound.h).
  // 0 when the monitor can go on; else the exit status: 2 a checkpoint of
  // another experiment, 1 files that cannot be used.
  int open(std::function<double()> now_s);
  // REQUIRES: open() returned 0. Watches the run to its end; the exit
  // status: 0 the world finished, 1 failed or the world gone, 130 stopped first.
  int run(NodeLink& link, util::ProgressLine& progress);

 private:
  bool stopped() const { return stop_.load(std::memory_order_relaxed); }

  MonitorProcessDef def_;
  Summarize summarize_;
  const std::atomic<bool>& stop_;
  std::ostream& err_;
  RunOutputs out_;
  std::optional<MonitorNode> node_;
};

}  // namespace swarm::monitor
