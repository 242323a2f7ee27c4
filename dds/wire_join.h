#pragma once
// JoinSample (core/inspected.h) <-> swarm_dds_Join and swarm_dds_JoinReply
// (topics swarm_join, robot -> world, and swarm_join_reply, world -> robot).
// Both are (nonce, robot id, ready); the bus hands them on as arguments.

#include <cstdint>
#include <string>

#include "core/inspected.h"
#include "swarm_dds.h"

namespace swarm::dds {

void to_wire(const JoinSample& j, swarm_dds_Join* out);
void to_wire(const JoinSample& j, swarm_dds_JoinReply* out);
// Refuses a join announcing an id not below `robots`; asking for a free one
// (robot id kAnyRobotId, core/messages.h) is always accepted.
std::string from_wire(const swarm_dds_Join& in, uint32_t robots, JoinSample* out);
// Never refuses: a reply is matched by its nonce, and its id 0xFFFFFFFF
// says no id was free.
std::string from_wire(const swarm_dds_JoinReply& in, JoinSample* out);

}  // namespace swarm::dds
