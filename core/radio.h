#pragma once
// The robot-to-robot radio (DESIGN.md §1, §5): addressed, unreliable,
// fire-and-forget. Implementations: InMemoryRadio (tests, the one-process
// swarm; deterministic), FaultyRadio (wraps any radio: loss, delay,
// duplication, nodes down), and DdsRadio (dds/dds_radio.h) between
// robot processes.

#include <cstdint>
#include <vector>

#include "core/gossip.h"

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

}  // namespace swarm
