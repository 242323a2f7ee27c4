#include "core/link_stats.h"

#include <algorithm>

namespace swarm {

uint64_t LinkStats::next_seq(uint32_t dest) {
  Peer& p = peers_[dest];
  p.count.peer = dest;
  return ++p.count.sent;
}

void LinkStats::on_received(uint32_t from, uint32_t incarnation, uint64_t seq, int64_t sent_ns,
                            int64_t now_ns) {
  Peer& p = peers_[from];
  p.count.peer = from;
  In& in = p.in;
  if (seq == 0) {  // not numbered: no sender of ours sends it
    ++p.count.duplicated;
    return;
  }
  // Numbers never seen in the run of numbers so far.
  const auto unseen = [&in] { return in.highest + 1 - in.base - in.unique; };
  if (!in.started || in.incarnation != incarnation) {
    // A new sender process: what the old one left unseen stays lost.
    if (in.started) in.lost_before += unseen();
    in = In{true, incarnation, 1, 0, 0, in.started ? in.lost_before : 0, {}};
  } else if (in.unique > 0 && ((seq > in.highest && seq - in.highest > kMaxJump) ||
                                (seq < in.base && in.base - seq > kMaxJump))) {
    // Numbering anew within the incarnation: from `seq` on.
    in.lost_before += unseen();
    in = In{true, incarnation, seq, seq - 1, 0, in.lost_before, {}};
  }
  if (seq > in.highest) {
    const uint64_t gap = seq - in.highest;
    if (gap >= kWindow) {
      in.seen.reset();
    } else {
      // Counted by steps, not up to seq: seq may be 2^64 - 1 (a loop to it
      // never ended, and hung the radio's receive thread).
      for (uint64_t k = 1; k <= gap; ++k) in.seen.reset((in.highest + k) % kWindow);
    }
    in.highest = seq;
  } else if (seq < in.base || in.highest - seq >= kWindow || in.seen.test(seq % kWindow)) {
    ++p.count.duplicated;
    return;
  } else {
    ++p.count.reordered;
  }
  in.seen.set(seq % kWindow);
  ++in.unique;
  ++p.count.received;
  p.count.lost = in.lost_before + unseen();
  const int64_t lat = now_ns - sent_ns;
  if (lat >= 0 && lat < kMaxLatencyNs) {
    const double us = static_cast<double>(lat) / 1000.0;
    ++p.count.latency_n;
    p.count.latency_sum_us += us;
    p.count.latency_max_us = std::max(p.count.latency_max_us, us);
  }
}

std::vector<LinkCount> LinkStats::snapshot() const {
  std::vector<LinkCount> out;
  out.reserve(peers_.size());
  for (const auto& [id, p] : peers_) out.push_back(p.count);
  return out;
}

}  // namespace swarm
