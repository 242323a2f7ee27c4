#pragma once
// What FaultyRadio (core/radio_faults.h) did to the messages it was
// given. In the one-process swarm one wrapper serves every robot; in the
// distributed swarm each robot's counts travel in its RobotStats and the
// monitor sums them into summary.json.

#include <cstdint>

#include "core/saturating.h"

namespace swarm {

struct FaultCounters {
  uint64_t sent = 0;          // calls to send()
  uint64_t dropped_loss = 0;  // by the loss models
  uint64_t dropped_down = 0;  // from/to a down node (at send or receive)
  uint64_t dropped_partition = 0;  // between groups of a partition
  uint64_t duplicated = 0;    // extra copies forwarded
  uint64_t forwarded = 0;     // handed to the inner radio (copies included)
  uint64_t delivered = 0;     // handed out by receive()
  uint64_t reordered = 0;     // held longer, so that later ones overtake them

  // Saturating: the counts come from other processes (core/saturating.h).
  FaultCounters& operator+=(const FaultCounters& o) {
    add_to(sent, o.sent);
    add_to(dropped_loss, o.dropped_loss);
    add_to(dropped_down, o.dropped_down);
    add_to(dropped_partition, o.dropped_partition);
    add_to(duplicated, o.duplicated);
    add_to(forwarded, o.forwarded);
    add_to(delivered, o.delivered);
    add_to(reordered, o.reordered);
    return *this;
  }
};

}  // namespace swarm
