#pragma once
// InMemoryRadio: the radio of tests and of the one-process swarm (docs/design.md, "What runs").
//
// Contract beyond Radio's:
//  - A message sent with `now` = t becomes receivable at tick t+1 or later,
//    never at t, so the order in which robots are stepped within a tick does
//    not change what anyone receives.
//  - Lossless. Per (sender, destination) pair delivery is FIFO.
//  - Deterministic order: receive() hands out the ready messages for a node
//    sorted by (send tick, sender id, send order), whatever order the senders
//    were stepped in.

#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include "core/radio.h"

namespace swarm {

class InMemoryRadio : public Radio {
 public:
  void send(GossipMessage msg, uint64_t now) override;
  void receive(uint32_t node, uint64_t now, std::vector<GossipMessage>& out) override;

  // Messages sent and not yet received, over all destinations.
  size_t in_flight() const;
  uint64_t sent_count() const { return sent_; }

  struct Entry {
    uint64_t sent_tick;
    uint64_t seq;  // global send order; ties within one sender and tick
    GossipMessage msg;
  };
  // What is in flight, for checkpoints: restore(state()) changes nothing.
  struct State {
    std::vector<Entry> pending;  // by destination, then queue order
    uint64_t seq = 0;
    uint64_t sent = 0;
  };
  State state() const;
  void restore(State s);

 private:
  std::vector<Entry>& queue(uint32_t node);
  std::vector<Entry>* find_queue(uint32_t node);
  // receive()'s work for a non-empty queue. Out of line so that the common
  // call, for an empty queue, saves no registers (that prologue was most of
  // receive()'s 2% of the one-process swarm).
  [[gnu::noinline]] void drain(std::vector<Entry>& q, uint64_t now, std::vector<GossipMessage>& out);

  // By destination: ids below kDense (every swarm's robots) index a vector,
  // since every robot looks up its queue every tick and a map walk cost 2%
  // of the one-process swarm; any larger id goes to the map.
  static constexpr uint32_t kDense = 4096;
  std::vector<std::vector<Entry>> dense_;
  std::map<uint32_t, std::vector<Entry>> sparse_;
  std::vector<Entry> ready_;                       // scratch for receive()
  uint64_t seq_ = 0;
  uint64_t sent_ = 0;
};

}  // namespace swarm
