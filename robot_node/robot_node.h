#pragma once
// A robot as a bus participant: Frame(t) in, Motor(t) out, plus an
// evaluation report whenever an evaluation ends. Same class in one process
// and in a robot_node process over DDS; gossip goes through the Robot's own
// radio, not the bus. Over DDS it also hears the world's final status.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "core/bus.h"
#include "core/tick_bound.h"
#include "robot_node/robot.h"

namespace swarm::robot {

class RobotNode : public FrameHandler, public StatusHandler {
 public:
  RobotNode(Robot* robot, Bus* bus) : robot_(robot), bus_(bus) {}

  void on_frame(const Frame& f) override;
  // on_frame() in two halves, for a caller that evaluates many robots'
  // controllers at once (ControllerBatch): begin_frame() is all of it up to
  // the motor (the checks, the robot's think(), its report) and says whether
  // a motor is due; if so, answer() publishes
  // robot().controller().act(f.sensors[robot().id()]), which it is given.
  bool begin_frame(const Frame& f);
  void answer(const Motor& m);
  // The world's word that the run is over, if it is plausible: a forged
  // `finished` from the far future is dropped and counted (issue 17). One
  // of the current tick still ends the run: only DDS Security stops that.
  void on_status(const WorldStatus& s) override;
  bool finished() const { return finished_; }
  uint64_t final_statuses_ahead() const { return final_statuses_ahead_; }

  // Called after an evaluation ended and before its report is published
  // (the robot_node process checkpoints here, so a report is never
  // published for a state that was not saved).
  std::function<void(const EvaluationReport&)> before_report;

  // Frames of ticks at or beyond `ticks` (the run's length) cannot be the
  // world's: they are dropped and counted (0: no bound).
  void set_run_ticks(uint64_t ticks) { run_ticks_ = ticks; }

  // Over DDS, where frames are untrusted: frames further ahead of our view
  // of time than an honest world can step (core/tick_bound.h) are dropped
  // and counted. Our view starts at the last tick answered (a resumed
  // robot's) or 0, now; `now_s` is the clock. Unset (one process): no bound.
  void bound_ticks(std::function<double()> now_s);
  // Whether a tick another sample gives (a status's) is plausible now.
  bool plausible_tick(uint64_t tick) const;

  const Robot& robot() const { return *robot_; }
  uint64_t frames_ignored() const { return frames_ignored_; }
  // Dropped: a tick before the last one answered, or beyond the run.
  uint64_t frames_stale() const { return frames_stale_; }
  uint64_t frames_beyond_run() const { return frames_beyond_run_; }
  uint64_t frames_repeated() const { return frames_repeated_; }
  // Dropped: further ahead than the world can have stepped (bound_ticks).
  uint64_t frames_ahead() const { return frames_ahead_; }
  // The last report published (for a checkpoint: republished on restart, the
  // monitor drops duplicates).
  const std::optional<EvaluationReport>& last_report() const { return last_report_; }
  void set_last_report(const std::optional<EvaluationReport>& r) { last_report_ = r; }
  uint64_t last_tick() const { return last_tick_; }
  // The robot's counters for swarm_robot_stats; the transport adds its
  // links. `evaluations`: reports published (a resumed robot counts its
  // earlier ones too).
  RobotStats stats(uint64_t evaluations) const;

 private:
  Robot* robot_;
  Bus* bus_;
  uint64_t last_tick_ = UINT64_MAX;  // the frame last answered
  Motor last_motor_;
  // The report of the frame begun last, if it ended an evaluation (a member,
  // not a local: zeroing a fresh one each tick was 3% of the swarm's time).
  std::optional<EvaluationReport> report_;
  std::optional<EvaluationReport> last_report_;
  uint64_t frames_ignored_ = 0;
  uint64_t frames_repeated_ = 0;
  uint64_t frames_stale_ = 0;
  uint64_t frames_beyond_run_ = 0;
  uint64_t frames_ahead_ = 0;
  uint64_t final_statuses_ahead_ = 0;
  bool finished_ = false;
  uint64_t run_ticks_ = 0;
  std::function<double()> now_s_;
  std::optional<TickBound> bound_;
};

// The robot_node program's last line: the evaluations published, the
// samples dropped by reason (`bus_dropped`: DdsBus::dropped_summary; the
// radio's drops when it gossips) and the exit status with its meaning.
std::string final_line(const RobotNode& node, uint64_t published, const std::string& bus_dropped,
                       std::optional<uint64_t> radio_dropped, int exit_status);

// The robot_node program's exit status: 1 when the world went silent
// (`world_gone`), 0 when the run ended (the world said so, or our last
// frame was the run's last of `ticks`), 130 when we were stopped first.
int exit_status(const RobotNode& node, bool world_gone, uint64_t ticks);

}  // namespace swarm::robot
