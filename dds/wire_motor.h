#pragma once
// MotorCommand <-> swarm_dds_Motor (topic swarm_motor, robot -> world).

#include <string>

#include "core/messages.h"
#include "swarm_dds.h"

namespace swarm::dds {

void to_wire(const MotorCommand& m, swarm_dds_Motor* out);
// Never refuses: the robot id, the tick and NaN wheels are judged by
// WorldNode, which knows the current frame and the swarm.
std::string from_wire(const swarm_dds_Motor& in, MotorCommand* out);

}  // namespace swarm::dds
