#include "dds/wire_motor.h"

namespace swarm::dds {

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

}  // namespace swarm::dds
