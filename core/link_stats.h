#pragma once
// Loss, duplication, reordering and latency per link of an addressed, lossy
// transport (the radio). The sender numbers its messages to each
// destination 1, 2, 3, ... within one incarnation (a random id per radio,
// so a restarted robot numbers afresh) and stamps its wall clock; the
// receiver counts per sender what arrived, which numbers never did, which
// came twice or after a higher one, and the one-way latency. Pure: the
// caller gives the times. Not thread-safe (DdsRadio holds its lock around it).

#include <bitset>
#include <cstdint>
#include <map>
#include <vector>

namespace swarm {

// Both directions of the link between us and `peer`, cumulative.
struct LinkCount {
  uint32_t peer = 0;
  uint64_t sent = 0;        // by us to peer
  uint64_t received = 0;    // from peer, each number once
  uint64_t lost = 0;        // numbers below the highest seen that never came
  uint64_t duplicated = 0;  // a number seen before (or too old to tell)
  uint64_t reordered = 0;   // came after a higher number
  uint64_t latency_n = 0;   // received with a plausible send time
  double latency_sum_us = 0.0;
  double latency_max_us = 0.0;
  double latency_mean_us() const { return latency_n ? latency_sum_us / latency_n : 0.0; }
  friend bool operator==(const LinkCount&, const LinkCount&) = default;
};

class LinkStats {
 public:
  // How far back duplicates are told from late arrivals.
  static constexpr uint64_t kWindow = 1024;
  // A number this far from the highest seen, either way, is no late or
  // lost message but a sender that numbers anew (issue 33: one forged
  // sample at highest + 10^12 made the link "100% lost" for the rest of the
  // run): counting starts again from it, as for a new incarnation, and the
  // gap is not counted as lost.
  static constexpr uint64_t kMaxJump = 1u << 20;
  // A latency outside [0, this) says the clocks disagree; it is not counted.
  static constexpr int64_t kMaxLatencyNs = 60'000'000'000;

  // The number for our next message to `dest` (counts it as sent).
  uint64_t next_seq(uint32_t dest);
  // A message from `from` arrived at `now_ns` (our wall clock).
  void on_received(uint32_t from, uint32_t incarnation, uint64_t seq, int64_t sent_ns,
                   int64_t now_ns);
  // One row per peer we sent to or heard from, by peer id.
  std::vector<LinkCount> snapshot() const;

 private:
  struct In {
    bool started = false;
    uint32_t incarnation = 0;
    uint64_t base = 1;           // the first number of this run of numbers
    uint64_t highest = 0;        // in this incarnation
    uint64_t unique = 0;         // numbers seen in this incarnation
    uint64_t lost_before = 0;    // of earlier incarnations
    std::bitset<kWindow> seen;   // bit seq % kWindow, for seq in (highest - kWindow, highest]
  };
  struct Peer {
    LinkCount count;
    In in;
  };
  std::map<uint32_t, Peer> peers_;
};

}  // namespace swarm
