#include "world_server/world_node.h"

#include <cmath>

namespace swarm::world {

const char* to_string(MotorReject r) {
  switch (r) {
    case MotorReject::kUnknownRobot: return "unknown robot id";
    case MotorReject::kWrongTick: return "tick is not the current frame's";
    case MotorReject::kNotFinite: return "wheel speed is NaN or infinite";
    case MotorReject::kDuplicate: return "second motor for the same tick";
    case MotorReject::kCount: break;
  }
  return "?";
}

WorldNode::WorldNode(World* world, Bus* bus, bool all_present)
    : world_(world), bus_(bus) {
  const size_t n = world_->sensors().size();
  motors_.assign(n, Motor{});
  present_.assign(n, all_present ? 1 : 0);
  answered_.assign(n, 0);
  present_count_ = all_present ? static_cast<uint32_t>(n) : 0;
  frame_.sensors.resize(n);
  frame_.plants_eaten.assign(n, 0);
}

void WorldNode::publish_frame() {
  frame_.tick = world_->tick();
  frame_.season = world_->season();
  frame_.sensors = world_->sensors();
  // plants_eaten_ of the world refers to the step that led to this frame.
  if (world_->tick() > 0) {
    frame_.plants_eaten = world_->plants_eaten();
  }
  bus_->publish(frame_);
}

void WorldNode::on_motor(const MotorCommand& m) {
  const auto reject = [&](MotorReject r) { ++rejected_[static_cast<int>(r)]; };
  if (m.robot_id >= motors_.size()) return reject(MotorReject::kUnknownRobot);
  if (!std::isfinite(m.motor.left) || !std::isfinite(m.motor.right)) {
    return reject(MotorReject::kNotFinite);
  }
  if (m.tick < world_->tick() && !present_[m.robot_id]) {
    // Too late for its tick, but the robot is alive: it is waited for again
    // from the next frame on (without this, a swarm whose robots all missed
    // one deadline ran on alone, every later motor arriving one tick late).
    // Its report still counts, so the monitor waits for it in order.
    set_present(m.robot_id, true);
    if (m.reported) ++reports_total_;
    ++late_;
    return;
  }
  if (m.tick != world_->tick()) return reject(MotorReject::kWrongTick);
  if (answered_[m.robot_id]) return reject(MotorReject::kDuplicate);
  if (!present_[m.robot_id]) set_present(m.robot_id, true);
  answered_[m.robot_id] = 1;
  if (m.reported) ++reports_total_;
  ++answered_count_;
  ++answered_present_;
  motors_[m.robot_id] = m.motor;
}

void WorldNode::set_present(uint32_t robot, bool present) {
  if (robot >= present_.size() || (present_[robot] != 0) == present) return;
  present_[robot] = present ? 1 : 0;
  if (present) {
    ++present_count_;
    if (answered_[robot]) ++answered_present_;
  } else {
    --present_count_;
    if (answered_[robot]) --answered_present_;
  }
}

void WorldNode::finish_tick() {
  const uint64_t t = world_->tick();
  for (uint32_t i = 0; i < motors_.size(); ++i) {
    if (!answered_[i]) {
      motors_[i] = Motor{};  // absent: the body stands still
      set_present(i, false);
    }
  }
  world_->step(motors_);
  const WorldStatus s = status(t);
  std::fill(answered_.begin(), answered_.end(), 0);
  answered_count_ = 0;
  answered_present_ = 0;
  bus_->publish(s);
  if (after_status) after_status(s);
}

uint64_t WorldNode::rejected_total() const {
  uint64_t n = 0;
  for (uint64_t r : rejected_) n += r;
  return n;
}

void WorldNode::publish_final_status() {
  WorldStatus s = status(world_->tick() == 0 ? 0 : world_->tick() - 1);
  s.finished = true;
  bus_->publish(s);
}

WorldStatus WorldNode::status(uint64_t tick) const {
  WorldStatus s;
  s.tick = tick;
  s.season = world_->season();
  s.robots = static_cast<uint32_t>(motors_.size());
  s.robots_present = present_count_;
  s.plants_eaten_total = world_->total_plants_eaten();
  s.collisions_total = world_->total_collisions();
  s.reports_total = reports_total_;
  s.tick_latency_us = timing_.latency_us;
  s.slowest_robot = timing_.slowest;
  s.deadlines_missed = timing_.deadlines_missed;
  return s;
}

}  // namespace swarm::world
