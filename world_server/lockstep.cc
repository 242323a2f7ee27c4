#include "world_server/lockstep.h"

#include <algorithm>

namespace swarm::world {

Lockstep::Lockstep(WorldNode* node, Bus* bus, Def def, Clock now)
    : node_(node), bus_(bus), def_(def), now_(std::move(now)) {}

void Lockstep::start() {
  last_present_ = node_->present_count();
  if (node_->world().tick() >= def_.ticks) {
    finished_ = true;
    return;
  }
  publish();
}

void Lockstep::publish() {
  node_->publish_frame();
  frame_at_ = sent_at_ = now_();
}

void Lockstep::on_motor(const MotorCommand& m) {
  if (finished_) return;
  node_->on_motor(m);
  if (node_->all_answered()) {
    const int64_t waited = now_() - frame_at_;
    node_->set_lockstep_timing(static_cast<uint64_t>(std::max<int64_t>(0, waited) / 1000),
                               m.robot_id, deadlines_missed_);
    advance();
  }
}

void Lockstep::advance() {
  node_->finish_tick();
  if (node_->present_count() != last_present_) {
    last_present_ = node_->present_count();
    if (on_presence) on_presence(last_present_, node_->world().tick());
  }
  if (node_->world().tick() >= def_.ticks) {
    finished_ = true;
    return;
  }
  publish();
}

int64_t Lockstep::on_timer() {
  if (finished_) return 0;
  if (node_->all_answered()) {
    // Nobody present to wait for (all gone, or none came): the world runs
    // on, one tick per call, so the caller can take joins in between.
    node_->set_lockstep_timing(0, WorldStatus::kNoRobot, deadlines_missed_);
    advance();
    return 0;
  }
  int64_t now = now_();
  if (now - frame_at_ >= def_.deadline_ns) {
    ++deadlines_missed_;
    node_->set_lockstep_timing(static_cast<uint64_t>((now - frame_at_) / 1000),
                               WorldStatus::kNoRobot, deadlines_missed_);
    advance();
    if (finished_) return 0;
    now = now_();
  } else if (now - sent_at_ >= def_.republish_ns) {
    // A robot may miss a frame sent before discovery matched it.
    bus_->publish(node_->frame());
    sent_at_ = now;
    ++republished_;
  }
  return std::max<int64_t>(1, std::min(frame_at_ + def_.deadline_ns, sent_at_ + def_.republish_ns) - now);
}

}  // namespace swarm::world
