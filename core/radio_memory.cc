#include "core/radio_memory.h"

#include <algorithm>
#include <tuple>
#include <utility>

namespace swarm {

std::vector<InMemoryRadio::Entry>& InMemoryRadio::queue(uint32_t node) {
  if (node >= kDense) return sparse_[node];
  if (node >= dense_.size()) dense_.resize(node + 1);
  return dense_[node];
}

std::vector<InMemoryRadio::Entry>* InMemoryRadio::find_queue(uint32_t node) {
  if (node < kDense) return node < dense_.size() ? &dense_[node] : nullptr;
  auto it = sparse_.find(node);
  return it == sparse_.end() ? nullptr : &it->second;
}

void InMemoryRadio::send(GossipMessage msg, uint64_t now) {
  const uint32_t to = msg.destination;
  queue(to).push_back(Entry{now, seq_++, std::move(msg)});
  ++sent_;
}

void InMemoryRadio::receive(uint32_t node, uint64_t now, std::vector<GossipMessage>& out) {
  std::vector<Entry>* found = find_queue(node);
  if (found != nullptr && !found->empty()) drain(*found, now, out);
}

void InMemoryRadio::drain(std::vector<Entry>& q, uint64_t now, std::vector<GossipMessage>& out) {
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
  for (const auto& q : dense_) s.pending.insert(s.pending.end(), q.begin(), q.end());
  for (const auto& [node, q] : sparse_) s.pending.insert(s.pending.end(), q.begin(), q.end());
  s.seq = seq_;
  s.sent = sent_;
  return s;
}

void InMemoryRadio::restore(State s) {
  dense_.clear();
  sparse_.clear();
  for (Entry& e : s.pending) queue(e.msg.destination).push_back(std::move(e));
  seq_ = s.seq;
  sent_ = s.sent;
}

size_t InMemoryRadio::in_flight() const {
  size_t n = 0;
  for (const auto& q : dense_) n += q.size();
  for (const auto& [node, q] : sparse_) n += q.size();
  return n;
}

}  // namespace swarm
