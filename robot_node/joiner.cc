#include "robot_node/joiner.h"

namespace swarm::robot {

Joiner::Joiner(uint64_t nonce, uint32_t id, double resend_seconds)
    : nonce_(nonce), id_(id), asked_for_any_(id == kAnyId), resend_(resend_seconds) {}

std::optional<Joiner::Ask> Joiner::due(bool ready, double now) {
  const int stage = ready ? 1 : 0;
  if (answered_[stage] || refused_) return std::nullopt;
  if (last_ask_[stage] && now - *last_ask_[stage] < resend_) return std::nullopt;
  last_ask_[stage] = now;
  return Ask{nonce_, id_, ready};
}

void Joiner::on_reply(uint64_t nonce, uint32_t id, bool ready) {
  if (nonce != nonce_ || refused_) return;
  answered_[ready ? 1 : 0] = true;
  if (id == kAnyId || (!asked_for_any_ && id != id_)) {
    refused_ = true;
    return;
  }
  id_ = id;
}

std::string Joiner::why_refused() const {
  if (!refused_) return "";
  if (asked_for_any_) return "the world has no free robot id";
  return "the world refused id " + std::to_string(id_) +
         ": another robot process holds it (is one already running with --id " +
         std::to_string(id_) + "?)";
}

}  // namespace swarm::robot
