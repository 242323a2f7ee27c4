#pragma once
// Who a DDS participant of the swarm is, as it says in its USER_DATA, so
// that swarm_inspect (and any DDS tool showing user data) can tell a robot
// from the world: "swarm;role=robot;robot=3;host=h;pid=42;process=robot_node".
// Pure: formatting and parsing only.

#include <cstdint>
#include <map>
#include <string>

namespace swarm {

struct Identity {
  std::string role;        // world, robot, monitor, inspect
  int64_t robot = -1;      // -1: not a robot, or not yet granted an id
  std::string host;
  int64_t pid = 0;
  std::string process;
};

std::string format_identity(const Identity& id);
// False when `user_data` is not a swarm identity (another DDS application,
// or none); fields it does not know are ignored.
bool parse_identity(const std::string& user_data, Identity* out);
// This process: host name, pid and program name filled in.
Identity this_process(const std::string& role, int64_t robot = -1);

}  // namespace swarm
