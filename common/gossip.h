#pragma once
// Newscast messages (DESIGN.md §5) as plain structs: what one robot's radio
// sends to exactly one other robot. The DDS edge converts these to wire types.
// Received messages are untrusted: the newscast code validates every field.

#include <cstdint>
#include <vector>

namespace swarm {

// One genome with its fitness, as a robot advertises it.
// genes = x_1..x_n, sigma_1..sigma_n, x_tau (2n+1 values, n = 42).
struct GenomeRecord {
  uint64_t id = 0;         // unique per genome: (robot id << 40) | serial
  uint64_t parent_a = 0;   // 0 = none (initial genome)
  uint64_t parent_b = 0;
  std::vector<double> genes;
  double fitness = 0.0;
  uint32_t evaluations = 0;
  friend bool operator==(const GenomeRecord&, const GenomeRecord&) = default;
};

// A newscast cache item: what `robot_id` held at `timestamp` (its tick).
struct CacheItem {
  uint32_t robot_id = 0;
  uint64_t timestamp = 0;
  std::vector<GenomeRecord> population;
  friend bool operator==(const CacheItem&, const CacheItem&) = default;
};

enum class GossipKind : uint8_t { kRequest = 0, kReply = 1 };

struct GossipMessage {
  GossipKind kind = GossipKind::kRequest;
  uint32_t sender = 0;
  uint32_t destination = 0;
  uint64_t exchange_id = 0;  // a reply echoes its request's id
  uint64_t sent_tick = 0;
  std::vector<CacheItem> items;  // sender's cache plus a fresh item about itself
  friend bool operator==(const GossipMessage&, const GossipMessage&) = default;
};

}  // namespace swarm
