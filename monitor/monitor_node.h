#pragma once
// The monitor as a bus participant: evaluation reports and world status in,
// metrics and run files out. Same class in one process and over DDS.
//
// Over DDS, reports (from 50 robots) and status (from the world) arrive in
// any order. So reports are held back and released in (tick, robot) order
// when the world's status for their tick is taken, and a status is taken
// only once as many reports have arrived as the world counted for it
// (WorldStatus::reports_total). In one process that condition always holds
// at once, so both transports give the same order and the same bits.
// Duplicates (a restarted robot republishes its last report) are dropped.

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/bus.h"
#include "core/tick_bound.h"
#include "monitor/run_outputs.h"
#include "monitor/swarm_metrics.h"

namespace swarm::monitor {

struct MonitorCounters {
  uint64_t reports = 0;           // taken in
  uint64_t duplicates = 0;        // dropped: not newer than that robot's last report
  uint64_t unknown_robot = 0;     // dropped: robot id out of range
  uint64_t late = 0;              // arrived after their tick was sampled (applied late)
  uint64_t statuses_forced = 0;   // taken without all their reports (see force_pending)
  uint64_t beyond_run = 0;        // dropped: a report or status of a tick at or past the run's end
  uint64_t reports_ahead = 0;     // dropped: a tick further than the swarm can have reached (bound_ticks)
  uint64_t statuses_ahead = 0;    // the same, statuses
  uint64_t implausible = 0;       // dropped: a report no honest evaluation can give (ReportLimits)
  uint64_t held_over = 0;         // dropped: more reports before the world's first status than can be held
};

// What an honest evaluation report holds (experiment/experiment.h computes it
// from the experiment): tau within the evolution's range, fitness exactly
// 100 plants / tau, no more plants than a robot can eat in tau ticks, and
// an end no earlier than tau ticks after its start, and after the robot's
// previous report. A report that breaks one is forged or corrupt: it never
// enters the metrics or evaluations.csv (issue 17).
struct ReportLimits {
  uint32_t tau_min = 1, tau_max = UINT32_MAX;
  double max_fitness = 1e300;  // also 100 x the plants a robot can eat in one tick
};
// "" if `r` is plausible under `limits` after the robot's previous report
// ended at `previous_end` (UINT64_MAX: none); else what is wrong.
std::string implausible_report(const EvaluationReport& r, const ReportLimits& limits, uint64_t previous_end);

class MonitorNode : public ReportHandler, public StatusHandler {
 public:
  // `out` may be null (no files: tests, benchmarks).
  MonitorNode(uint32_t robots, const MetricsDef& def, std::vector<SeasonPhase> phases,
              RunOutputs* out);

  // Reports and statuses of ticks at or beyond `ticks` (the run's length)
  // cannot be the swarm's: dropped and counted (0: no bound).
  void set_run_ticks(uint64_t ticks) { run_ticks_ = ticks; }
  // Reports that break `limits` are dropped and counted (unset: none).
  void set_report_limits(const ReportLimits& limits) { limits_ = limits; }
  // Over DDS, where samples are untrusted: reports and statuses further
  // ahead of our view of time than the swarm can have stepped
  // (core/tick_bound.h) are dropped and counted. The view starts at the
  // first status the world sends, not at a checkpoint's tick: a monitor
  // started again after a crash, or late, is replayed reports of every tick
  // since (transient-local), all plausible once the world says where it
  // is. Reports that come before that status are held (at most
  // kHeldPerRobot a robot, as many as a robot's writer keeps) and judged
  // when it comes. `now_s` is the clock. Unset: no bound.
  static constexpr size_t kHeldPerRobot = 1000;
  void bound_ticks(std::function<double()> now_s);
  bool plausible_tick(uint64_t tick) const;
  size_t reports_held() const { return held_.size(); }

  void on_report(const EvaluationReport& r) override;
  void on_status(const WorldStatus& s) override;
  // Takes every queued status even though some of their reports are missing
  // (a robot died with a report in flight); the DDS monitor calls this when
  // a status has waited too long.
  void force_pending();
  size_t statuses_waiting() const { return statuses_.size(); }
  // The run is over after `ticks` world steps: no report with a later tick
  // can come, so the sample due at `ticks` (if any) is taken now.
  void finish(uint64_t ticks);

  const SwarmMetrics& metrics() const { return metrics_; }
  const WorldStatus& last_status() const { return last_status_; }
  const MonitorCounters& counters() const { return counters_; }

  SwarmMetrics::State state() const { return metrics_.state(); }
  // REQUIRES: nothing pending (in one process: between ticks).
  void restore(const SwarmMetrics::State& s);

  // What a DDS monitor needs to continue after a crash (monitor_checkpoint.h):
  // the metrics, and per robot the tick after its last report *released*
  // (written): reports received but still pending are not in it, so that
  // the robots' replay of their recent reports (transient-local) brings
  // them again, while the released ones come back as duplicates.
  struct ResumeState {
    SwarmMetrics::State metrics;
    std::vector<uint64_t> next_tick;
    uint64_t released = 0, taken_tick = 0;
    bool any_taken = false;
  };
  ResumeState resume_state() const;
  // The files (RunOutputs) must be at the offsets saved with `s`.
  void resume(const ResumeState& s);

 private:
  bool complete(const WorldStatus& s) const;
  void drain();
  void take(const WorldStatus& s);
  void release_reports_up_to(uint64_t tick);
  void anchor(uint64_t tick);
  void write_new_samples();

  SwarmMetrics metrics_;
  RunOutputs* out_;
  WorldStatus last_status_;
  std::vector<EvaluationReport> pending_;  // reports not yet released
  std::deque<WorldStatus> statuses_;       // statuses waiting for their reports
  std::vector<uint64_t> next_tick_;        // per robot: a report must be at or after this
  std::vector<uint64_t> released_next_;    // per robot: after its last released report
  uint64_t released_ = 0;                  // reports handed to the metrics
  uint64_t taken_tick_ = 0;                // highest status tick taken
  bool any_taken_ = false;
  size_t written_ = 0;                     // samples already written
  uint64_t run_ticks_ = 0;
  std::optional<ReportLimits> limits_;
  std::function<double()> now_s_;
  std::optional<TickBound> bound_;         // set at the first status (bound_ticks)
  std::vector<EvaluationReport> held_;     // reports before it
  MonitorCounters counters_;
};

}  // namespace swarm::monitor
