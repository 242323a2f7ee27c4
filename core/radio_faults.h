#pragma once
// FaultyRadio: wraps any Radio and injects seeded faults (docs/design.md, "What runs": the
// application-level fault wrapper). It assumes nothing about the inner radio
// (the one-process swarm wraps InMemoryRadio; a robot process's DdsRadio
// gets its loss from Cyclone instead): faults are decided when a message is
// handed to send() and, for delay and down nodes, when it comes out of
// receive().
//
// Faults, in the order they are applied to one sent message:
//  1. down nodes: a message from or to a node that is down is dropped;
//  2. partitions: while a partition is on, a message between two of its
//     groups is dropped (no randomness: the split is the node id modulo the
//     group count, which mixes the swarm as well as any split, since the
//     radio reaches every robot wherever it is);
//  3. loss: Gilbert-Elliott two-state channel (if enabled), one per sending
//     node, stepped once per message that node sends, then independent loss
//     with probability `loss` (both may apply). A burst is thus a run of one
//     robot's own messages, as over DDS, where each robot process wraps its
//     own radio: one channel shared by the swarm would spread a burst over
//     the messages of many robots sent in the same tick, which is close to
//     independent loss for each of them;
//  4. duplication: a surviving message is sent twice with probability
//     `duplicate`.
// On receive: a node that is down drains and discards everything; otherwise
// each message is held `delay` ticks after the inner radio produced it, and
// with probability `reorder` 1..reorder_max_ticks more, so that messages
// behind it overtake it.
// All randomness comes from Rng(seed, Rng::kRadioFaultStream); a fault that
// is off draws nothing, so turning one on changes no other fault's draws
// before its first use.

#include <cstdint>
#include <set>
#include <map>
#include <vector>

#include "core/fault_counters.h"
#include "core/radio.h"
#include "core/rng.h"

namespace swarm {

struct FaultDef {
  double loss = 0.0;  // independent loss probability per message
  // Gilbert-Elliott bursty loss: each sender's channel changes state once
  // per message it sends.
  bool gilbert_elliott = false;
  double p_good_to_bad = 0.0;
  double p_bad_to_good = 1.0;
  double loss_in_good = 0.0;
  double loss_in_bad = 1.0;
  uint64_t delay = 0;      // extra ticks a message is held on the receive side
  double duplicate = 0.0;  // probability a surviving message is delivered twice
  double reorder = 0.0;    // probability a received message is held longer
  uint64_t reorder_max_ticks = 0;  // ... by 1..this many ticks (uniform)
  // The swarm split into `groups` (node id mod groups) during [from, to).
  struct Partition {
    uint32_t groups = 2;
    uint64_t from_tick = 0;
    uint64_t to_tick = 0;
  };
  std::vector<Partition> partitions;

  // Any fault on: the radio needs the wrapper.
  bool any() const {
    return loss > 0 || gilbert_elliott || delay > 0 || duplicate > 0 || reorder > 0 || !partitions.empty();
  }
};

class FaultyRadio : public Radio {
 public:
  // `inner` must outlive this wrapper.
  FaultyRadio(Radio& inner, FaultDef def, uint64_t seed);

  void send(GossipMessage msg, uint64_t now) override;
  void receive(uint32_t node, uint64_t now, std::vector<GossipMessage>& out) override;

  // A down node sends and receives nothing until brought back up.
  void set_down(uint32_t node, bool down);
  bool is_down(uint32_t node) const { return down_.count(node) != 0; }

  const FaultCounters& counters() const { return counters_; }
  const FaultDef& def() const { return def_; }
  // Whether `node`'s Gilbert-Elliott channel is in the bad state.
  bool channel_bad(uint32_t node) const { return bad_.count(node) != 0; }
  // Whether a partition separates `a` from `b` at tick `now`.
  bool partitioned(uint32_t a, uint32_t b, uint64_t now) const;

  struct Held {
    uint64_t release;
    GossipMessage msg;
  };
  // Everything the wrapper holds, for checkpoints: restore(state()) changes
  // nothing. `held` is by destination, then arrival order.
  struct State {
    Rng::State rng{};
    std::set<uint32_t> bad;  // senders whose channel is in the bad state
    std::set<uint32_t> down;
    std::vector<Held> held;
    FaultCounters counters;
  };
  State state() const;
  void restore(State s);

 private:
  bool lose_one(uint32_t sender);

  Radio& inner_;
  FaultDef def_;
  Rng rng_;
  std::set<uint32_t> bad_;  // senders whose channel is bad
  std::set<uint32_t> down_;
  std::map<uint32_t, std::vector<Held>> held_;  // by destination, arrival order
  std::vector<GossipMessage> scratch_;
  FaultCounters counters_;
};

}  // namespace swarm
