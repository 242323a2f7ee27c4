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

JoinAskers::Entry& JoinAskers::entry(uint64_t nonce) {
  const auto [it, fresh] = by_nonce_.try_emplace(nonce);
  if (fresh) {
    order_.push_back(nonce);
    if (order_.size() > kMax) {
      by_nonce_.erase(order_.front());  // never `nonce`: it is the newest
      order_.pop_front();
    }
  }
  return it->second;
}

uint32_t JoinAskers::note(uint64_t nonce, SenderId s) {
  if (!s.known()) return kNoRobot;
  Entry& e = entry(nonce);
  if (e.sender.known()) return kNoRobot;
  e.sender = s;
  return e.robot;
}

SenderId JoinAskers::grant(uint64_t nonce, uint32_t robot) {
  Entry& e = entry(nonce);
  e.robot = robot;
  return e.sender;
}

SenderId JoinAskers::sender(uint64_t nonce) const {
  const auto it = by_nonce_.find(nonce);
  return it == by_nonce_.end() ? SenderId{} : it->second.sender;
}

bool IncarnationOwners::check(uint32_t sender, uint32_t incarnation, SenderId s) {
  if (!s.known() || sender >= robots_) return true;
  const auto [it, fresh] = owners_.try_emplace(sender, Owner{incarnation, s});
  Owner& o = it->second;
  if (fresh || o.process == s) {
    o.incarnation = incarnation;
    return true;
  }
  if (o.incarnation == incarnation) return false;
  o = Owner{incarnation, s};  // a new incarnation: a restarted robot
  return true;
}

}  // namespace swarm
