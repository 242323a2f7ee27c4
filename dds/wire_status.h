#pragma once
// WorldStatus <-> swarm_dds_WorldStatus (topics swarm_status, world ->
// monitor, and swarm_control, world -> robots: the same type).

#include <string>

#include "core/messages.h"
#include "swarm_dds.h"

namespace swarm::dds {

void to_wire(const WorldStatus& s, swarm_dds_WorldStatus* out);
// Refuses a status with more robots present than robots; its ticks are
// judged by the receiver (core/tick_bound.h).
std::string from_wire(const swarm_dds_WorldStatus& in, WorldStatus* out);

}  // namespace swarm::dds
