#include "dds/wire_join.h"

namespace swarm::dds {

void to_wire(const JoinSample& j, swarm_dds_Join* out) {
  out->nonce = j.nonce;
  out->robot_id = j.robot_id;
  out->ready = j.ready;
}

void to_wire(const JoinSample& j, swarm_dds_JoinReply* out) {
  out->nonce = j.nonce;
  out->robot_id = j.robot_id;
  out->ready = j.ready;
}

std::string from_wire(const swarm_dds_Join& in, uint32_t robots, JoinSample* out) {
  if (in.robot_id != kAnyRobotId && in.robot_id >= robots) {
    return "join as robot " + std::to_string(in.robot_id) + " of " + std::to_string(robots);
  }
  out->nonce = in.nonce;
  out->robot_id = in.robot_id;
  out->ready = in.ready;
  return "";
}

std::string from_wire(const swarm_dds_JoinReply& in, JoinSample* out) {
  out->nonce = in.nonce;
  out->robot_id = in.robot_id;
  out->ready = in.ready;
  return "";
}

}  // namespace swarm::dds
