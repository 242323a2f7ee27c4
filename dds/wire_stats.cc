#include "dds/wire_stats.h"

#include <cmath>

#include "dds/wire_sequence.h"

namespace swarm::dds {

void to_wire(const RobotStats& r, WireRobotStats* out) {
  out->msg.robot_id = r.robot_id;
  out->msg.tick = r.tick;
  out->msg.evaluations = r.evaluations;
  const MindInView& m = r.mind;
  out->msg.mind = {m.tau, m.evaluation_ticks, m.evaluation_plants, m.fitness, m.sigma, m.genome_id, m.lineage};
  out->msg.cache_fill = r.cache_fill;
  out->msg.radio_dropped = r.radio_dropped;
  out->links.assign(r.links.size(), swarm_dds_Link{});
  for (size_t i = 0; i < r.links.size(); ++i) {
    const LinkCount& c = r.links[i];
    swarm_dds_Link& w = out->links[i];
    w.peer = c.peer;
    w.sent = c.sent;
    w.received = c.received;
    w.lost = c.lost;
    w.duplicated = c.duplicated;
    w.reordered = c.reordered;
    w.latency_n = c.latency_n;
    w.latency_sum_us = c.latency_sum_us;
    w.latency_max_us = c.latency_max_us;
  }
  out->rejected.assign(r.rejected.size(), swarm_dds_Count{});
  for (size_t i = 0; i < r.rejected.size(); ++i) {
    // The writer only reads the string (dds_write serialises at once).
    out->rejected[i].name = const_cast<char*>(r.rejected[i].first.c_str());
    out->rejected[i].n = r.rejected[i].second;
  }
  detail::point(out->msg.links, out->links);
  detail::point(out->msg.rejected, out->rejected);
  const FaultCounters& f = r.faults;
  out->msg.faults = {f.sent, f.dropped_loss, f.dropped_down, f.dropped_partition,
                     f.duplicated, f.forwarded, f.delivered, f.reordered};
}

std::string from_wire(const swarm_dds_RobotStats& in, uint32_t robots, RobotStats* out) {
  if (in.robot_id >= robots) return "robot stats from robot " + std::to_string(in.robot_id);
  if (in.links._length > robots) return "robot stats with more links than robots";
  if (in.rejected._length > 64) return "robot stats with too many reject reasons";
  if (!std::isfinite(in.mind.fitness) || !std::isfinite(in.mind.sigma) || in.mind.sigma < 0) {
    return "robot stats with a non-finite fitness or sigma";
  }
  out->robot_id = in.robot_id;
  out->tick = in.tick;
  out->evaluations = in.evaluations;
  const swarm_dds_Mind& m = in.mind;
  out->mind = {m.tau, m.evaluation_ticks, m.evaluation_plants, m.fitness, m.sigma, m.genome_id, m.lineage};
  out->cache_fill = in.cache_fill;
  out->radio_dropped = in.radio_dropped;
  out->links.clear();
  for (uint32_t i = 0; i < in.links._length; ++i) {
    const swarm_dds_Link& w = in.links._buffer[i];
    if (w.peer >= robots) return "robot stats with a link to robot " + std::to_string(w.peer);
    if (!std::isfinite(w.latency_sum_us) || !std::isfinite(w.latency_max_us)) {
      return "robot stats with a non-finite latency";
    }
    LinkCount c;
    c.peer = w.peer;
    c.sent = w.sent;
    c.received = w.received;
    c.lost = w.lost;
    c.duplicated = w.duplicated;
    c.reordered = w.reordered;
    c.latency_n = w.latency_n;
    c.latency_sum_us = w.latency_sum_us;
    c.latency_max_us = w.latency_max_us;
    out->links.push_back(c);
  }
  out->rejected.clear();
  for (uint32_t i = 0; i < in.rejected._length; ++i) {
    const char* name = in.rejected._buffer[i].name;
    out->rejected.emplace_back(name ? std::string(name).substr(0, 64) : "", in.rejected._buffer[i].n);
  }
  const swarm_dds_FaultCounts& f = in.faults;
  out->faults = {f.sent, f.dropped_loss, f.dropped_down, f.dropped_partition,
                 f.duplicated, f.forwarded, f.delivered, f.reordered};
  return "";
}

}  // namespace swarm::dds
