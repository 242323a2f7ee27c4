#include "robot_node/robot_flags.h"

#include "util/text.h"

namespace swarm::robot {

std::vector<std::string> robot_flag_names() {
  return {"id", "checkpoint-every", "radio-loss-permille", "idle-timeout", "join-timeout", "discovery-timeout"};
}

std::string parse_robot_flags(const util::Flags& flags, uint32_t robots, RobotProcessDef* def,
                              uint64_t* radio_loss_permille) {
  uint64_t every = 1, loss = 0, idle = 30, join = 30, discovery = 90;
  if (!util::parse_u64(flags.get("checkpoint-every", "1"), &every) || every == 0 ||
      !util::parse_u64(flags.get("radio-loss-permille", "0"), &loss) || loss > 1000 ||
      !util::parse_u64(flags.get("idle-timeout", "30"), &idle) ||
      !util::parse_u64(flags.get("join-timeout", flags.get("idle-timeout", "30")), &join) ||
      !util::parse_u64(flags.get("discovery-timeout", "90"), &discovery)) {
    return "--checkpoint-every >= 1, --radio-loss-permille in [0, 1000], --idle-timeout, --join-timeout and "
           "--discovery-timeout in seconds";
  }
  def->id = Joiner::kAnyId;
  if (flags.has("id")) {
    uint64_t id = 0;
    if (!util::parse_u64(flags.get("id"), &id) || id >= robots) {
      return "--id must be in [0, " + std::to_string(robots - 1) + "], got '" + flags.get("id") + "'";
    }
    def->id = static_cast<uint32_t>(id);
  }
  def->checkpoint_every = every;
  def->idle_s = static_cast<double>(idle);
  def->join_s = static_cast<double>(join);
  def->discovery_s = static_cast<double>(discovery);
  *radio_loss_permille = loss;
  return "";
}

}  // namespace swarm::robot
