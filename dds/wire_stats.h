#pragma once
// RobotStats, with its LinkCount rows and FaultCounters, <->
// swarm_dds_RobotStats (topic swarm_robot_stats, robot -> monitor and
// swarm_inspect).

#include <cstdint>
#include <string>
#include <vector>

#include "core/messages.h"
#include "swarm_dds.h"

namespace swarm::dds {

// The encoder fills `msg`, whose sequences point into the vectors beside
// it; the reject reasons' names borrow the strings of the RobotStats given.
struct WireRobotStats {
  swarm_dds_RobotStats msg{};
  std::vector<swarm_dds_Link> links;
  std::vector<swarm_dds_Count> rejected;
};
void to_wire(const RobotStats& r, WireRobotStats* out);
// Refuses stats from a robot not below `robots`, with more links than
// robots or a link to a robot not below `robots`, a non-finite latency, or
// more than 64 reject reasons. A reason's name is cut to 64 characters.
std::string from_wire(const swarm_dds_RobotStats& in, uint32_t robots, RobotStats* out);

}  // namespace swarm::dds
