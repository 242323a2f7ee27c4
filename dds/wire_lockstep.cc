#include "dds/wire_lockstep.h"

#include "dds/wire_sequence.h"

namespace swarm::dds {

void to_wire(const LockstepWindow& w, WireLockstep* out) {
  out->msg.tick = w.tick;
  out->msg.ticks = w.ticks;
  out->msg.sum_us = w.sum_us;
  out->msg.max_us = w.max_us;
  out->histogram.assign(w.histogram.begin(), w.histogram.end());
  out->last_robot.clear();
  out->last_count.clear();
  for (const auto& [robot, n] : w.last) {
    out->last_robot.push_back(robot);
    out->last_count.push_back(n);
  }
  out->msg.deadlines_missed = w.deadlines_missed;
  out->msg.robots = w.robots;
  out->msg.present_min = w.present_min;
  out->msg.present_max = w.present_max;
  out->msg.present_last = w.present_last;
  detail::point(out->msg.histogram, out->histogram);
  detail::point(out->msg.last_robot, out->last_robot);
  detail::point(out->msg.last_count, out->last_count);
}

std::string from_wire(const swarm_dds_LockstepWindow& in, uint32_t robots, LockstepWindow* out) {
  if (in.histogram._length != static_cast<uint32_t>(LockstepWindow::kBuckets)) {
    return "lockstep window with " + std::to_string(in.histogram._length) + " buckets";
  }
  if (in.last_robot._length != in.last_count._length || in.last_robot._length > robots) {
    return "lockstep window with mismatched slowest-robot lists";
  }
  if (in.present_min > in.present_max || in.present_max > in.robots) {
    return "lockstep window with more robots present than robots";
  }
  out->tick = in.tick;
  out->ticks = in.ticks;
  out->sum_us = in.sum_us;
  out->max_us = in.max_us;
  out->histogram.assign(in.histogram._buffer, in.histogram._buffer + in.histogram._length);
  out->last.clear();
  for (uint32_t i = 0; i < in.last_robot._length; ++i) {
    if (in.last_robot._buffer[i] >= robots) return "lockstep window naming robot " + std::to_string(in.last_robot._buffer[i]);
    out->last.emplace_back(in.last_robot._buffer[i], in.last_count._buffer[i]);
  }
  out->deadlines_missed = in.deadlines_missed;
  out->robots = in.robots;
  out->present_min = in.present_min;
  out->present_max = in.present_max;
  out->present_last = in.present_last;
  return "";
}

}  // namespace swarm::dds
