#include "dds/wire_status.h"

namespace swarm::dds {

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

}  // namespace swarm::dds
