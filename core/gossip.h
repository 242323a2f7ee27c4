#pragma once
// Newscast messages (docs/design.md, "Newscast and how gossip is addressed") as plain structs: what one robot's radio
// sends to exactly one other robot. The DDS edge converts these to wire types
// (dds/dds_convert.h lists every codec of each message).
// Received messages are untrusted: the newscast code validates every field.

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

namespace swarm {

// Newscast's cache size c (docs/design.md, "Defaults for what the paper leaves open": 20, after PeerSim's newscast example). Robots address
// their gossip in c groups by default (dds/dds_radio.h), so the radio's
// and the inspector's defaults follow it.
constexpr uint32_t kDefaultCacheSize = 20;

// One genome with its fitness, as a robot advertises it.
// genes = x_1..x_n, sigma_1..sigma_n, x_tau (2n+1 values, n = 42).
struct GenomeRecord {
  uint64_t id = 0;         // unique per genome: (robot id << 40) | serial
  uint64_t parent_a = 0;   // 0 = none (initial genome)
  uint64_t parent_b = 0;
  // The root ancestor by first parents (an initial genome is its own), for
  // watchers to colour lineages by; evolution never reads it.
  uint64_t lineage = 0;
  std::vector<double> genes;
  double fitness = 0.0;
  uint32_t evaluations = 0;
  friend bool operator==(const GenomeRecord&, const GenomeRecord&) = default;
};

// A robot's population as it travels in cache items: immutable once built
// and shared by every copy, so copying a message copies pointers, not
// genomes. (Newscast sends its whole cache at every exchange; copying the
// genomes and validating them again at every hop took 45% of the
// one-process swarm's time.) Reads like a const std::vector<GenomeRecord>.
class Population {
 public:
  Population() = default;
  Population(std::vector<GenomeRecord> genomes)  // NOLINT: implicit on purpose
      : p_(std::make_shared<const Body>(std::move(genomes))) {}

  const std::vector<GenomeRecord>& genomes() const { return p_ ? p_->genomes : no_genomes(); }
  size_t size() const { return genomes().size(); }
  bool empty() const { return genomes().empty(); }
  auto begin() const { return genomes().begin(); }
  auto end() const { return genomes().end(); }
  const GenomeRecord& operator[](size_t i) const { return genomes()[i]; }
  friend bool operator==(const Population& a, const Population& b) {
    return a.p_ == b.p_ || a.genomes() == b.genomes();
  }

  // A receiver that validated this population against its limits (given as
  // a non-zero fingerprint) records so, and later hops skip the work. Only
  // the validator writes it; a population decoded from the wire is new and
  // unmarked, so untrusted input is always checked.
  bool validated_for(uint64_t limits) const {
    return p_ && p_->validated.load(std::memory_order_relaxed) == limits;
  }
  void mark_validated(uint64_t limits) const {
    if (p_) p_->validated.store(limits, std::memory_order_relaxed);
  }

 private:
  struct Body {
    explicit Body(std::vector<GenomeRecord> g) : genomes(std::move(g)) {}
    std::vector<GenomeRecord> genomes;
    mutable std::atomic<uint64_t> validated{0};
  };
  static const std::vector<GenomeRecord>& no_genomes() {
    static const std::vector<GenomeRecord> none;
    return none;
  }
  std::shared_ptr<const Body> p_;
};

// A newscast cache item: what `robot_id` held at `timestamp` (its tick).
struct CacheItem {
  uint32_t robot_id = 0;
  uint64_t timestamp = 0;
  Population population;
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
