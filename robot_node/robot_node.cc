#include "robot_node/robot_node.h"

#include <spdlog/spdlog.h>

#include <optional>

#include "robot_node/mind_view.h"
#include "util/text.h"

namespace swarm::robot {

void RobotNode::on_frame(const Frame& f) {
  if (begin_frame(f)) answer(robot_->controller().act(f.sensors[robot_->id()]));
}

bool RobotNode::begin_frame(const Frame& f) {
  const uint32_t id = robot_->id();
  if (id >= f.sensors.size() || id >= f.plants_eaten.size()) {
    ++frames_ignored_;
    return false;
  }
  // The world's ticks only grow and end with the run: a frame from beyond
  // it, or from before the last one answered, is no frame of this world's.
  if (run_ticks_ != 0 && f.tick >= run_ticks_) {
    if (frames_beyond_run_++ == 0) {
      spdlog::warn("robot {}: a frame of tick {}, beyond the run's {} ticks: dropped (and any more)", id, f.tick,
                   run_ticks_);
    }
    return false;
  }
  if (bound_ && !bound_->accept(f.tick, now_s_())) {
    if (frames_ahead_++ == 0) {
      spdlog::warn("robot {}: a frame of tick {}, beyond tick {} that the world can have reached: dropped (and "
                   "any more)", id, f.tick, bound_->limit(now_s_()));
    }
    return false;
  }
  if (last_tick_ != UINT64_MAX && f.tick < last_tick_) {
    if (frames_stale_++ == 0) {
      spdlog::warn("robot {}: a frame of tick {}, before tick {} answered last: dropped (and any more; a "
                   "checkpoint of another run?)", id, f.tick, last_tick_);
    }
    return false;
  }
  // A republished frame (the world's wait timed out before our answer came)
  // gets the same answer again; the robot never steps twice for one tick.
  if (f.tick == last_tick_) {
    ++frames_repeated_;
    bus_->publish(MotorCommand{id, f.tick, last_motor_, false});
    return false;
  }
  last_tick_ = f.tick;
  robot_->think(f.tick, f.plants_eaten[id], report_);
  // The report goes first: when the world has our motor, the monitor can
  // count on the report being on its way (reliable, same participant).
  if (report_) {
    if (before_report) before_report(*report_);
    bus_->publish(*report_);
    last_report_ = *report_;
  }
  return true;
}

void RobotNode::answer(const Motor& m) {
  last_motor_ = m;
  bus_->publish(MotorCommand{robot_->id(), last_tick_, m, report_.has_value()});
}

void RobotNode::on_status(const WorldStatus& s) {
  if (!s.finished) return;
  if (!plausible_tick(s.tick)) {
    if (final_statuses_ahead_++ == 0) {
      spdlog::warn("robot {}: a final status of tick {}, further than the world can be: dropped (and any more)",
                   robot_->id(), s.tick);
    }
    return;
  }
  finished_ = true;
}

void RobotNode::bound_ticks(std::function<double()> now_s) {
  now_s_ = std::move(now_s);
  bound_.emplace(last_tick_ == UINT64_MAX ? 0 : last_tick_, now_s_());
}

bool RobotNode::plausible_tick(uint64_t tick) const { return !bound_ || bound_->plausible(tick, now_s_()); }

RobotStats RobotNode::stats(uint64_t evaluations) const {
  RobotStats s;
  s.robot_id = robot_->id();
  s.tick = last_tick_ == UINT64_MAX ? 0 : last_tick_;
  s.evaluations = evaluations;
  s.mind = mind_of(*robot_);
  s.cache_fill = static_cast<uint32_t>(robot_->cache_fill());
  const NewscastStats& n = robot_->newscast_stats();
  for (int r = 0; r < kRejectCount; ++r) {
    if (n.rejected[r] > 0) s.rejected.emplace_back(reject_name(static_cast<Reject>(r)), n.rejected[r]);
  }
  return s;
}

std::string final_line(const RobotNode& node, uint64_t published, const std::string& bus_dropped,
                       std::optional<uint64_t> radio_dropped, int exit_status) {
  const auto n = [](uint64_t v) { return std::to_string(v); };
  return "robot_node: robot " + n(node.robot().id()) + ": " + n(published) + " evaluations published; dropped: frames " +
         n(node.frames_ignored()) + " without our slot, " + n(node.frames_stale()) + " stale, " +
         n(node.frames_beyond_run()) + " beyond the run, " + n(node.frames_ahead()) +
         " ahead of time; final statuses " + n(node.final_statuses_ahead()) + " ahead of time; " + bus_dropped +
         (radio_dropped ? "; radio dropped " + n(*radio_dropped) : "") + "; " + util::exit_meaning(exit_status);
}

int exit_status(const RobotNode& node, bool world_gone, uint64_t ticks) {
  if (world_gone) return 1;
  const bool last_answered = node.last_tick() != UINT64_MAX && node.last_tick() + 1 >= ticks;
  return node.finished() || last_answered ? 0 : 130;
}

}  // namespace swarm::robot
