#include "common/radio_memory.h"

#include <algorithm>
#include <tuple>
#include <utility>

namespace swarm {

void InMemoryRadio::send(const GossipMessage& msg, uint64_t now) {
  queues_[msg.destination].push_back(Entry{now, seq_++, msg});
  ++sent_;
}

void InMemoryRadio::receive(uint32_t node, uint64_t now, std::vector<GossipMessage>& out) {
  auto it = queues_.find(node);
  if (it == queues_.end() || it->second.empty()) return;
  std::vector<Entry>& q = it->second;
  // Ready = sent strictly before `now`. Keep the others in their order.
  ready_.clear();
  size_t keep = 0;
  for (size_t i = 0; i < q.size(); ++i) {
    if (q[i].sent_tick < now) {
      ready_.push_back(std::move(q[i]));
    } else {
      if (keep != i) q[keep] = std::move(q[i]);
      ++keep;
    }
  }
  q.resize(keep);
  std::sort(ready_.begin(), ready_.end(), [](const Entry& a, const Entry& b) {
    return std::tie(a.sent_tick, a.msg.sender, a.seq) < std::tie(b.sent_tick, b.msg.sender, b.seq);
  });
  for (Entry& e : ready_) out.push_back(std::move(e.msg));
  ready_.clear();
}

InMemoryRadio::State InMemoryRadio::state() const {
  State s;
  for (const auto& [node, q] : queues_) s.pending.insert(s.pending.end(), q.begin(), q.end());
  s.seq = seq_;
  s.sent = sent_;
  return s;
}

void InMemoryRadio::restore(State s) {
  queues_.clear();
  for (Entry& e : s.pending) queues_[e.msg.destination].push_back(std::move(e));
  seq_ = s.seq;
  sent_ = s.sent;
}

size_t InMemoryRadio::in_flight() const {
  size_t n = 0;
  for (const auto& [node, q] : queues_) n += q.size();
  return n;
}

}  // namespace swarm
