#include "dds/dds_convert.h"

#include <cmath>

namespace swarm::dds {
namespace {

template <class Seq, class T>
void point(Seq& seq, std::vector<T>& v) {
  seq._maximum = static_cast<uint32_t>(v.size());
  seq._length = static_cast<uint32_t>(v.size());
  seq._buffer = v.data();
  seq._release = false;
}

}  // namespace

void to_wire(const Frame& f, WireFrame* out) {
  const size_t n = f.sensors.size();
  out->sensors.resize(n * kSensorCount);
  for (size_t i = 0; i < n; ++i) {
    for (int k = 0; k < kSensorCount; ++k) out->sensors[i * kSensorCount + k] = f.sensors[i][k];
  }
  out->plants.assign(f.plants_eaten.begin(), f.plants_eaten.end());
  out->msg.tick = f.tick;
  out->msg.season = f.season;
  out->msg.robots = static_cast<uint32_t>(n);
  point(out->msg.sensors, out->sensors);
  point(out->msg.plants_eaten, out->plants);
}

std::string from_wire(const swarm_dds_Frame& in, uint32_t expected_robots, Frame* out,
                      uint32_t only) {
  if (in.robots != expected_robots) {
    return "frame for " + std::to_string(in.robots) + " robots, expected " +
           std::to_string(expected_robots);
  }
  if (in.sensors._length != in.robots * kSensorCount || in.plants_eaten._length != in.robots) {
    return "frame arrays do not match its robot count";
  }
  if (in.season < 1 || in.season > 3) return "frame season " + std::to_string(in.season);
  if (only != kAllSlots && only >= in.robots) return "frame has no slot for robot " + std::to_string(only);
  out->tick = in.tick;
  out->season = in.season;
  out->sensors.resize(in.robots);
  out->plants_eaten.resize(in.robots);
  const uint32_t first = only == kAllSlots ? 0 : only;
  const uint32_t last = only == kAllSlots ? in.robots : only + 1;
  for (uint32_t i = first; i < last; ++i) {
    for (int k = 0; k < kSensorCount; ++k) {
      const float v = in.sensors._buffer[i * kSensorCount + k];
      if (!(v >= 0.0f && v <= 1.0f)) return "sensor value outside [0,1] or NaN";
      out->sensors[i][k] = v;
    }
    const int32_t e = in.plants_eaten._buffer[i];
    if (e < 0 || e > 1000) return "plants eaten out of range";
    out->plants_eaten[i] = e;
  }
  return "";
}

void to_wire(const MotorCommand& m, swarm_dds_Motor* out) {
  out->robot_id = m.robot_id;
  out->tick = m.tick;
  out->left = m.motor.left;
  out->right = m.motor.right;
  out->reported = m.reported;
}

std::string from_wire(const swarm_dds_Motor& in, MotorCommand* out) {
  // Robot id, tick and finiteness are judged by WorldNode (it knows now).
  out->robot_id = in.robot_id;
  out->tick = in.tick;
  out->motor = Motor{in.left, in.right};
  out->reported = in.reported;
  return "";
}

void to_wire(const EvaluationReport& r, swarm_dds_EvaluationReport* out) {
  out->robot_id = r.robot_id;
  out->tick = r.tick;
  out->tau = r.tau;
  out->fitness = r.fitness;
  out->plants = r.plants;
  out->is_child = r.is_child;
  out->genome_id = r.genome_id;
  out->parent_a = r.parent_a;
  out->parent_b = r.parent_b;
  out->genome_fitness = r.genome_fitness;
  out->genome_evaluations = r.genome_evaluations;
  out->cache_fill = r.cache_fill;
  out->gossip_sent = r.gossip_sent;
  out->gossip_received = r.gossip_received;
  out->gossip_rejected = r.gossip_rejected;
  // Borrowed: `r` outlives the write.
  out->cache_peers._buffer = const_cast<uint32_t*>(r.cache_peers.data());
  out->cache_peers._length = out->cache_peers._maximum = static_cast<uint32_t>(r.cache_peers.size());
  out->cache_peers._release = false;
  out->cache_age_mean = r.cache_age_mean;
}

std::string from_wire(const swarm_dds_EvaluationReport& in, uint32_t robots,
                      EvaluationReport* out) {
  if (in.robot_id >= robots) return "report from unknown robot " + std::to_string(in.robot_id);
  if (!std::isfinite(in.fitness) || in.fitness < 0 || !std::isfinite(in.genome_fitness)) {
    return "report fitness is not a finite non-negative number";
  }
  if (in.tau == 0) return "report with tau 0";
  if (in.cache_peers._length > robots) return "report with more cache peers than robots";
  for (uint32_t k = 0; k < in.cache_peers._length; ++k) {
    if (in.cache_peers._buffer[k] >= robots) return "report names an unknown cache peer";
  }
  if (!std::isfinite(in.cache_age_mean) || in.cache_age_mean < 0) {
    return "report cache age is not a finite non-negative number";
  }
  out->robot_id = in.robot_id;
  out->tick = in.tick;
  out->tau = in.tau;
  out->fitness = in.fitness;
  out->plants = in.plants;
  out->is_child = in.is_child;
  out->genome_id = in.genome_id;
  out->parent_a = in.parent_a;
  out->parent_b = in.parent_b;
  out->genome_fitness = in.genome_fitness;
  out->genome_evaluations = in.genome_evaluations;
  out->cache_fill = in.cache_fill;
  out->gossip_sent = in.gossip_sent;
  out->gossip_received = in.gossip_received;
  out->gossip_rejected = in.gossip_rejected;
  out->cache_peers.assign(in.cache_peers._buffer, in.cache_peers._buffer + in.cache_peers._length);
  out->cache_age_mean = in.cache_age_mean;
  return "";
}

void to_wire(const WorldStatus& s, swarm_dds_WorldStatus* out) {
  out->tick = s.tick;
  out->season = s.season;
  out->robots = s.robots;
  out->robots_present = s.robots_present;
  out->plants_eaten_total = s.plants_eaten_total;
  out->collisions_total = s.collisions_total;
  out->reports_total = s.reports_total;
  out->finished = s.finished;
  out->tick_latency_us = s.tick_latency_us;
  out->slowest_robot = s.slowest_robot;
  out->deadlines_missed = s.deadlines_missed;
}

std::string from_wire(const swarm_dds_WorldStatus& in, WorldStatus* out) {
  if (in.robots_present > in.robots) return "status with more robots present than robots";
  out->tick = in.tick;
  out->season = in.season;
  out->robots = in.robots;
  out->robots_present = in.robots_present;
  out->plants_eaten_total = in.plants_eaten_total;
  out->collisions_total = in.collisions_total;
  out->reports_total = in.reports_total;
  out->finished = in.finished;
  out->tick_latency_us = in.tick_latency_us;
  out->slowest_robot = in.slowest_robot;
  out->deadlines_missed = in.deadlines_missed;
  return "";
}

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
  point(out->msg.histogram, out->histogram);
  point(out->msg.last_robot, out->last_robot);
  point(out->msg.last_count, out->last_count);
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

void to_wire(const RobotStats& r, WireRobotStats* out) {
  out->msg.robot_id = r.robot_id;
  out->msg.tick = r.tick;
  out->msg.evaluations = r.evaluations;
  out->msg.tau = r.tau;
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
  point(out->msg.links, out->links);
  point(out->msg.rejected, out->rejected);
  const FaultCounters& f = r.faults;
  out->msg.faults = {f.sent, f.dropped_loss, f.dropped_down, f.dropped_partition,
                     f.duplicated, f.forwarded, f.delivered, f.reordered};
}

std::string from_wire(const swarm_dds_RobotStats& in, uint32_t robots, RobotStats* out) {
  if (in.robot_id >= robots) return "robot stats from robot " + std::to_string(in.robot_id);
  if (in.links._length > robots) return "robot stats with more links than robots";
  if (in.rejected._length > 64) return "robot stats with too many reject reasons";
  out->robot_id = in.robot_id;
  out->tick = in.tick;
  out->evaluations = in.evaluations;
  out->tau = in.tau;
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

void to_wire(const GossipMessage& m, WireGossip* out) {
  size_t genomes = 0;
  for (const auto& it : m.items) genomes += it.population.size();
  out->items.assign(m.items.size(), swarm_dds_CacheItem{});
  out->genomes.assign(genomes, swarm_dds_Genome{});
  size_t g = 0;
  for (size_t i = 0; i < m.items.size(); ++i) {
    const CacheItem& it = m.items[i];
    swarm_dds_CacheItem& w = out->items[i];
    w.robot_id = it.robot_id;
    w.timestamp = it.timestamp;
    w.population._buffer = out->genomes.data() + g;
    w.population._length = w.population._maximum = static_cast<uint32_t>(it.population.size());
    w.population._release = false;
    for (const GenomeRecord& r : it.population) {
      swarm_dds_Genome& wg = out->genomes[g++];
      wg.id = r.id;
      wg.parent_a = r.parent_a;
      wg.parent_b = r.parent_b;
      // The wire type is read-only for the writer: pointing at our genes
      // avoids a copy (dds_write serialises before returning).
      wg.genes._buffer = const_cast<double*>(r.genes.data());
      wg.genes._length = wg.genes._maximum = static_cast<uint32_t>(r.genes.size());
      wg.genes._release = false;
      wg.fitness = r.fitness;
      wg.evaluations = r.evaluations;
    }
  }
  out->msg.kind = static_cast<uint8_t>(m.kind);
  out->msg.sender = m.sender;
  out->msg.destination = m.destination;
  out->msg.exchange_id = m.exchange_id;
  out->msg.sent_tick = m.sent_tick;
  point(out->msg.items, out->items);
}

std::string from_wire(const swarm_dds_Gossip& in, const GossipLimits& lim, GossipMessage* out) {
  if (in.kind > 1) return "gossip kind " + std::to_string(in.kind);
  if (in.items._length > lim.max_items) {
    return "gossip with " + std::to_string(in.items._length) + " items (limit " +
           std::to_string(lim.max_items) + ")";
  }
  out->kind = in.kind == 0 ? GossipKind::kRequest : GossipKind::kReply;
  out->sender = in.sender;
  out->destination = in.destination;
  out->exchange_id = in.exchange_id;
  out->sent_tick = in.sent_tick;
  out->items.clear();
  out->items.reserve(in.items._length);
  for (uint32_t i = 0; i < in.items._length; ++i) {
    const swarm_dds_CacheItem& w = in.items._buffer[i];
    if (w.population._length > lim.max_population) return "gossip item population too large";
    std::vector<GenomeRecord> pop;
    pop.reserve(w.population._length);
    for (uint32_t k = 0; k < w.population._length; ++k) {
      const swarm_dds_Genome& wg = w.population._buffer[k];
      if (wg.genes._length > lim.max_genes) return "gossip genome with too many genes";
      GenomeRecord r;
      r.id = wg.id;
      r.parent_a = wg.parent_a;
      r.parent_b = wg.parent_b;
      r.genes.assign(wg.genes._buffer, wg.genes._buffer + wg.genes._length);
      r.fitness = wg.fitness;
      r.evaluations = wg.evaluations;
      pop.push_back(std::move(r));
    }
    out->items.push_back(CacheItem{w.robot_id, w.timestamp, Population(std::move(pop))});
  }
  return "";
}

}  // namespace swarm::dds
