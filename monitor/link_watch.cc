#include "monitor/link_watch.h"

#include "core/saturating.h"

namespace swarm::monitor {
namespace {

const LinkCount* find(const RobotStats* s, uint32_t peer) {
  if (!s) return nullptr;
  for (const LinkCount& c : s->links) {
    if (c.peer == peer) return &c;
  }
  return nullptr;
}

const RobotStats* get(const std::map<uint32_t, RobotStats>& m, uint32_t id) {
  const auto it = m.find(id);
  return it == m.end() ? nullptr : &it->second;
}

// later - earlier, 0 if the counter went back (a robot restarted afresh).
uint64_t diff(uint64_t later, uint64_t earlier) { return later >= earlier ? later - earlier : later; }

}  // namespace

void LinkWatch::on_stats(const RobotStats& s) {
  first_.try_emplace(s.robot_id, s);
  latest_[s.robot_id] = s;
}

std::vector<LinkRow> LinkWatch::rows() const {
  std::map<std::pair<uint32_t, uint32_t>, LinkRow> pairs;
  for (const auto& [id, s] : latest_) {
    const RobotStats* first = get(first_, id);
    for (const LinkCount& c : s.links) {
      const LinkCount* c0 = find(first, c.peer);
      const LinkCount zero;
      const LinkCount& b = c0 ? *c0 : zero;
      // As sender: id -> peer.
      LinkRow& out = pairs[{id, c.peer}];
      out.from = id;
      out.to = c.peer;
      out.sent = diff(c.sent, b.sent);
      // As receiver: peer -> id.
      LinkRow& in = pairs[{c.peer, id}];
      in.from = c.peer;
      in.to = id;
      in.received = diff(c.received, b.received);
      in.lost = diff(c.lost, b.lost);
      in.duplicated = diff(c.duplicated, b.duplicated);
      in.reordered = diff(c.reordered, b.reordered);
      const bool restarted = c.latency_n < b.latency_n;
      const uint64_t n = restarted ? c.latency_n : c.latency_n - b.latency_n;
      const double sum = restarted ? c.latency_sum_us : c.latency_sum_us - b.latency_sum_us;
      in.latency_mean_us = n ? sum / static_cast<double>(n) : 0.0;
      in.latency_max_us = c.latency_max_us;
    }
  }
  std::vector<LinkRow> out;
  out.reserve(pairs.size());
  for (auto& [k, r] : pairs) {
    if (r.sent || r.received || r.lost || r.duplicated) out.push_back(r);
  }
  return out;
}

double LinkWatch::loss() const {
  uint64_t received = 0, lost = 0;
  for (const LinkRow& r : rows()) {
    add_to(received, r.received);
    add_to(lost, r.lost);
  }
  const uint64_t all = saturating_add(received, lost);
  return all ? static_cast<double>(lost) / static_cast<double>(all) : 0.0;
}

FaultCounters LinkWatch::fault_totals() const {
  FaultCounters t;
  for (const auto& [id, s] : latest_) t += s.faults;
  return t;
}

}  // namespace swarm::monitor
