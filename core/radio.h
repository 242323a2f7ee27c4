#pragma once
// The robot-to-robot radio (docs/design.md, "What runs", "Newscast and how gossip is addressed"): addressed, unreliable,
// fire-and-forget. Implementations: InMemoryRadio (tests, the one-process
// swarm; deterministic), FaultyRadio (wraps any radio: loss, delay,
// duplication, nodes down), and DdsRadio (dds/dds_radio.h) between
// robot processes.

#include <cstdint>
#include <string>
#include <vector>

#include "core/gossip.h"
#include "core/link_stats.h"

namespace swarm {

class Radio {
 public:
  virtual ~Radio() = default;
  // Hands `msg` to the radio for msg.destination. Never blocks, never fails
  // loudly: a lost message is simply not delivered. `now` is the sender's tick.
  // By value: a sender that gives its message away (std::move) saves the
  // copy of its items (21 shared populations for a full cache).
  virtual void send(GossipMessage msg, uint64_t now) = 0;
  // Appends to `out` every message that has arrived for `node` by tick `now`,
  // in a deterministic order, and forgets them.
  virtual void receive(uint32_t node, uint64_t now, std::vector<GossipMessage>& out) = 0;
};

// A radio between processes that counts what it carries (dds::DdsRadio):
// what a robot process publishes in its stats and says at its end.
class CountingRadio : public Radio {
 public:
  // Per peer: what we sent it, and what it sent us as the sequence numbers
  // tell (core/link_stats.h).
  virtual std::vector<LinkCount> links() const = 0;
  // Messages received and dropped before the robot saw them.
  virtual uint64_t dropped() const = 0;
  // Its counters in words, for the robot's log.
  virtual std::string summary() const = 0;
};

}  // namespace swarm
