// DdsBus's writing side: what each role publishes, and how many readers
// and writers it has matched (dds/dds_bus.h).
#include "dds/dds_bus.h"

#include <algorithm>

namespace swarm::dds {

void DdsBus::publish(const Frame& f) {
  to_wire(f, &wire_frame_);
  check(dds_write(w_frame_.get(), &wire_frame_.msg), "dds_write(frame)");
}

void DdsBus::publish(const MotorCommand& m) {
  swarm_dds_Motor w{};
  to_wire(m, &w);
  check(dds_write(w_motor_.get(), &w), "dds_write(motor)");
}

void DdsBus::publish(const EvaluationReport& r) {
  swarm_dds_EvaluationReport w{};
  to_wire(r, &w);
  check(dds_write(w_report_.get(), &w), "dds_write(report)");
}

void DdsBus::publish(const WorldStatus& s) {
  swarm_dds_WorldStatus w{};
  to_wire(s, &w);
  check(dds_write(w_status_.get(), &w), "dds_write(status)");
  if (s.finished) check(dds_write(w_control_.get(), &w), "dds_write(control)");
}

void DdsBus::publish_join(uint64_t nonce, uint32_t robot_id, bool ready) {
  join_nonce_ = nonce;
  swarm_dds_Join w{};
  to_wire(JoinSample{nonce, robot_id, ready}, &w);
  check(dds_write(w_join_.get(), &w), "dds_write(join)");
}

void DdsBus::publish_join_reply(uint64_t nonce, uint32_t robot_id, bool ready) {
  // A grant binds the robot's id to the process that asked (taken in
  // poll(), just before). The same ask again (a lost reply), even from
  // another process that copied its nonce, keeps the first binding.
  if (nonce == joining_nonce_ && robot_id < def_.robots && joining_.known() && bound_nonce_[robot_id] != nonce) {
    robots_.bind(robot_id, joining_);
    bound_nonce_[robot_id] = nonce;
  }
  swarm_dds_JoinReply w{};
  to_wire(JoinSample{nonce, robot_id, ready}, &w);
  check(dds_write(w_join_reply_.get(), &w), "dds_write(join reply)");
}

void DdsBus::publish(const RobotStats& s) {
  WireRobotStats w;
  to_wire(s, &w);
  check(dds_write(w_stats_.get(), &w.msg), "dds_write(robot stats)");
}

void DdsBus::publish(const LockstepWindow& w) {
  WireLockstep wire;
  to_wire(w, &wire);
  check(dds_write(w_lockstep_.get(), &wire.msg), "dds_write(lockstep)");
}

void DdsBus::publish(const ArenaView& v) {
  to_wire(v, &wire_view_);
  check(dds_write(w_view_.get(), &wire_view_.msg), "dds_write(view)");
}

void DdsBus::wait_for_acks(int64_t timeout_ns) {
  for (const Entity* w : {&w_frame_, &w_motor_, &w_report_, &w_status_, &w_control_, &w_join_,
                          &w_join_reply_}) {
    if (*w) dds_wait_for_acks(w->get(), timeout_ns);
  }
}

namespace {
uint32_t readers_matched(const Entity& writer) {
  dds_publication_matched_status_t st{};
  if (!writer || dds_get_publication_matched_status(writer.get(), &st) < 0) return 0;
  return st.current_count;
}
}  // namespace

uint32_t DdsBus::report_readers() const { return readers_matched(w_report_); }
uint32_t DdsBus::status_readers() const { return readers_matched(w_status_); }
uint32_t DdsBus::join_readers() const { return readers_matched(w_join_); }

uint32_t DdsBus::lockstep_matched() const {
  const bool world = role_ == Role::kWorld;
  const Entity& w = world ? w_frame_ : w_motor_;
  const Entity& r = world ? r_motor_ : r_frame_;
  if (!w || !r) return 0;
  dds_publication_matched_status_t pub{};
  dds_subscription_matched_status_t sub{};
  if (dds_get_publication_matched_status(w.get(), &pub) < 0 ||
      dds_get_subscription_matched_status(r.get(), &sub) < 0) {
    return 0;
  }
  return std::min(pub.current_count, sub.current_count);
}

}  // namespace swarm::dds
