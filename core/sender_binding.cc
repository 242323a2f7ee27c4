#include "core/sender_binding.h"

namespace swarm {

void SenderBinding::bind(uint32_t id, SenderId s) {
  if (id < bound_.size()) bound_[id] = s;
}

SenderBinding::Verdict SenderBinding::check(uint32_t id, SenderId s, bool trust_first) {
  if (id >= bound_.size()) return Verdict::kUnbound;
  SenderId& b = bound_[id];
  if (!b.known()) {
    if (!trust_first || !s.known()) return Verdict::kUnbound;
    b = s;
    return Verdict::kFirst;
  }
  return b == s ? Verdict::kSame : Verdict::kOther;
}

SenderId SenderBinding::bound(uint32_t id) const { return id < bound_.size() ? bound_[id] : SenderId{}; }

void JoinAskers::note(uint64_t nonce, SenderId s) {
  if (!s.known() || !by_nonce_.emplace(nonce, s).second) return;
  order_.push_back(nonce);
  if (order_.size() > kMax) {
    by_nonce_.erase(order_.front());
    order_.pop_front();
  }
}

SenderId JoinAskers::sender(uint64_t nonce) const {
  const auto it = by_nonce_.find(nonce);
  return it == by_nonce_.end() ? SenderId{} : it->second;
}

}  // namespace swarm
