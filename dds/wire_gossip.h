#pragma once
// GossipMessage, with its CacheItems and GenomeRecords, <-> swarm_dds_Gossip
// (topic swarm_gossip on the radio domain, robot -> robot). The radio
// stamps the envelope's incarnation, seq and sent_ns itself (DdsRadio); the
// inspector reads them beside the message (core/inspected.h GossipSample).
// The protobuf twin, for the one-process checkpoint's messages in flight, is
// robot_node/state_codec.h (save_message, load_message).

#include <cstdint>
#include <string>
#include <vector>

#include "core/gossip.h"
#include "swarm_dds.h"

namespace swarm::dds {

// The encoder fills `msg`, whose items and populations point into the
// vectors beside it and whose genes borrow those of the message given.
struct WireGossip {
  swarm_dds_Gossip msg{};
  std::vector<swarm_dds_CacheItem> items;
  std::vector<swarm_dds_Genome> genomes;
};
void to_wire(const GossipMessage& m, WireGossip* out);

// Limits guard against samples that would make us allocate absurdly; the
// newscast validates the content (genes, fitness, ids) afterwards.
struct GossipLimits {
  uint32_t max_items = 64;
  uint32_t max_population = 16;
  uint32_t max_genes = 1024;
  // Senders and destinations are robot ids below this (issue 33: gossip
  // from 24,046 made-up senders grew the radio's per-sender table without
  // bound).
  uint32_t robots = 1u << 16;
};
// Refuses a kind other than request (0) or reply (1), a sender or
// destination that is no robot of the swarm, and a message beyond `lim`.
std::string from_wire(const swarm_dds_Gossip& in, const GossipLimits& lim, GossipMessage* out);

}  // namespace swarm::dds
