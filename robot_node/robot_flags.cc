#include "robot_node/robot_flags.h"

#include "util/text.h"

namespace swarm::robot {

std::vector<std::string> robot_flag_names() {
  return {"id", "checkpoint-every", "radio-loss-permille", "idle-timeout", "join-timeout", "discovery-timeout"};
}

std::string parse_robot_flags(const util::Flags& flags, uint32_t robots, RobotProcessDef* def,
                              uint64_t* radio_loss_permille) {
  uint64_t every = 1, loss = 0, idle = 30, join = 30, discovery = 90;
  constexpr uint64_t kMaxSeconds = 1'000'000;
  for (const std::string& why :
       {flags.whole_number("checkpoint-every", 1, 1, 1'000'000'000, &every, " evaluations"),
        flags.whole_number("radio-loss-permille", 0, 0, 1000, &loss, " per mille"),
        flags.whole_number("idle-timeout", 30, 1, kMaxSeconds, &idle, " seconds"),
        flags.whole_number("join-timeout", idle, 1, kMaxSeconds, &join, " seconds"),
        flags.whole_number("discovery-timeout", 90, 0, kMaxSeconds, &discovery, " seconds")}) {
    if (!why.empty()) return why;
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
