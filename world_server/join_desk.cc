#include "world_server/join_desk.h"

namespace swarm::world {

JoinDesk::JoinDesk(WorldNode* node, uint32_t robots)
    : node_(node), holders_(robots, 0), ever_present_(robots, 0) {}

std::string JoinDesk::refusal(uint32_t id, uint64_t nonce) const {
  if (id >= holders_.size()) {
    return "id " + std::to_string(id) + " is not in [0, " + std::to_string(holders_.size() - 1) +
           "]";
  }
  const uint64_t h = holders_[id];
  if (h == 0 || h == nonce) return "";
  // Held, but its robot was present and is gone: a restart takes it over.
  if (ever_present_[id] && !node_->present(id)) return "";
  return "id " + std::to_string(id) + " is held by another robot process" +
         (node_->present(id) ? " that is running" : " that is still joining");
}

JoinDesk::Answer JoinDesk::on_join(uint64_t nonce, uint32_t id, bool ready) {
  if (nonce == 0) return {kAnyId, false, "nonce 0"};
  auto it = grants_.find(nonce);
  if (it != grants_.end() && it->second.id != kAnyId && holders_[it->second.id] != nonce) {
    // This nonce's id passed to a restarted robot: this one is stale now.
    it->second = {kAnyId, false, "id " + std::to_string(it->second.id) +
                                     " was taken over by a restarted robot"};
  }
  if (it == grants_.end()) {
    Answer first;
    if (id == kAnyId) {
      for (uint32_t i = 0; i < holders_.size() && first.id == kAnyId; ++i) {
        if (holders_[i] == 0) first.id = i;
      }
      if (first.id == kAnyId) first.why = "no free robot id";
    } else if (first.why = refusal(id, nonce); first.why.empty()) {
      first.id = id;
    }
    if (first.id != kAnyId) {
      holders_[first.id] = nonce;
      ever_present_[first.id] = 0;
    }
    it = grants_.emplace(nonce, first).first;
  }
  Answer a = it->second;
  if (ready && a.id != kAnyId && !node_->present(a.id)) {
    node_->set_present(a.id, true);
    ever_present_[a.id] = 1;
    a.joined = true;
  }
  return a;
}

}  // namespace swarm::world
