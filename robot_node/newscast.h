#pragma once
// Newscast (Jelasity & van Steen; docs/design.md, "Newscast and how gossip is addressed") as a pure state machine: no
// threads, no clock, no radio. The owner feeds it received messages and calls
// tick() once per tick; both append the messages to send to `out`.
//
// Protocol as implemented (choices the design leaves open are in docs/robot.md):
//  - Cache of at most c items, one per robot id, never one about ourselves,
//    kept sorted freshest first (timestamp desc, robot id asc).
//  - Every `period` ticks (first exchange at a random phase within the first
//    period, so a swarm does not fire on one tick) pick a peer uniformly from
//    the cache, or a seed peer (with probability 1 - fill/c, always while the
//    cache is empty; with a full cache with probability seed_contact, 0 by
//    default), and send it a request: our cache (minus any item about the peer) plus a fresh item
//    about ourselves. The peer replies the same way, built before it merges.
//  - Fire-and-forget: at most one exchange is pending; a reply is accepted
//    if it arrives by sent_tick + reply_timeout, otherwise the exchange is
//    counted as timed out and forgotten. Nothing ever waits.
//  - Items older than max_item_age leave the cache (checked once per period),
//    so dead robots age out even when the live swarm cannot fill the cache.
//  - Every received message is validated (see Reject). Envelope problems
//    reject the whole message; a bad item is dropped and the rest is used.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/gossip.h"
#include "core/rng.h"
#include "robot_node/robot_def.h"

namespace swarm::proto {
class NewscastState;
}

namespace swarm::robot {

enum class Reject : uint8_t {
  // Whole message rejected:
  kWrongDestination = 0,  // destination is not this robot
  kFromSelf,              // sender claims to be this robot
  kBadSender,             // sender id > max_robot_id
  kBadKind,               // neither request nor reply
  kFromFuture,            // sent_tick > now + future_tolerance
  kTooManyItems,          // more than max_message_items items
  kDuplicateItem,         // two items about the same robot id
  kStaleReply,            // reply to no pending exchange: late, duplicated or unsolicited
  // One item dropped, the rest of the message used:
  kItemAboutSelf,         // an item about this robot
  kItemBadRobotId,        // item robot id > max_robot_id
  kItemFromFuture,        // item timestamp > now + future_tolerance
  kPopulationTooLarge,    // more than max_population genomes
  kWrongGeneCount,        // a genome without exactly 2n+1 genes
  kNonFinite,             // NaN or infinite gene or fitness
  kOutOfRange,            // a gene outside the experiment's GeneSpace, x_tau outside
                          // [0,1], or fitness outside [0, max_fitness]
  kCount
};
inline constexpr int kRejectCount = static_cast<int>(Reject::kCount);
inline constexpr bool is_item_level(Reject r) { return r >= Reject::kItemAboutSelf; }
const char* reject_name(Reject r);

struct NewscastStats {
  uint64_t requests_sent = 0;
  uint64_t replies_sent = 0;
  uint64_t received = 0;   // messages handed to on_message
  uint64_t accepted = 0;   // messages that passed the envelope checks
  uint64_t exchanges_started = 0;
  uint64_t exchanges_completed = 0;  // our request answered in time
  uint64_t exchanges_timed_out = 0;
  uint64_t items_merged = 0;    // items that entered the cache
  uint64_t items_aged_out = 0;  // items removed for age
  std::array<uint64_t, kRejectCount> rejected{};  // by reason

  uint64_t count(Reject r) const { return rejected[static_cast<int>(r)]; }
  uint64_t messages_rejected() const;  // sum of the message-level reasons
  uint64_t items_dropped() const;      // sum of the item-level reasons
};

class Newscast {
 public:
  // `seed_peers` are contacted while the cache is not full (always while it
  // is empty, else with probability 1 - fill/c); self is ignored. Received
  // genomes must lie in `genes`: gene_space() of the swarm's EvolutionDef.
  Newscast(uint32_t self, const NewscastDef& def, const GeneSpace& genes, uint64_t seed,
           std::vector<uint32_t> seed_peers);

  // Handles one received (untrusted) message at tick `now`. A valid request
  // is answered by appending a reply to `out`. `own` is our population, for
  // the fresh item about ourselves.
  void on_message(GossipMessage&& msg, uint64_t now, const Population& own,
                  std::vector<GossipMessage>& out);
  // Periodic work for tick `now`: expire a pending exchange, and when due age
  // out old items and start an exchange (appending a request to `out`).
  void tick(uint64_t now, const Population& own, std::vector<GossipMessage>& out);

  const std::vector<CacheItem>& cache() const { return cache_; }
  size_t cache_fill() const { return cache_.size(); }
  const NewscastStats& stats() const { return stats_; }
  bool exchange_pending() const { return pending_; }
  uint32_t self() const { return self_; }
  const NewscastDef& def() const { return def_; }
  const GeneSpace& gene_space() const { return genes_; }
  const std::vector<uint32_t>& seed_peers() const { return seed_peers_; }

  // Whole state, including the RNG and the pending exchange.
  void save(proto::NewscastState* out) const;
  // "" on success; otherwise the reason, and this object is unchanged.
  std::string restore(const proto::NewscastState& in);

 private:
  Reject check_envelope(const GossipMessage& m, uint64_t now);
  Reject check_population(const CacheItem& item) const;
  Reject check_population_genes(const CacheItem& item) const;
  void merge(std::vector<CacheItem>& items, uint64_t now);
  void build(GossipKind kind, uint32_t to, uint64_t exchange_id, uint64_t now,
             const Population& own, std::vector<GossipMessage>& out) const;
  void count_reject(Reject r, uint32_t from);

  static constexpr Reject kOk = Reject::kCount;

  uint32_t self_;
  NewscastDef def_;
  GeneSpace genes_;
  uint64_t limits_;  // fingerprint of the validation limits in def_ (never 0)
  Rng rng_;
  std::vector<uint32_t> seed_peers_;
  std::vector<CacheItem> cache_;
  bool scheduled_ = false;
  uint64_t next_exchange_tick_ = 0;
  uint64_t next_exchange_serial_ = 1;
  bool pending_ = false;
  uint64_t pending_exchange_id_ = 0;
  uint32_t pending_peer_ = 0;
  uint64_t pending_deadline_ = 0;
  NewscastStats stats_;
  std::vector<uint32_t> ids_scratch_;
  // merge(): which cache items were replaced, and the runs it merges.
  std::vector<uint8_t> replaced_scratch_;
  std::vector<int32_t> slot_scratch_;  // by robot id: its index in cache_, or -1
  std::vector<CacheItem> fresh_scratch_, merged_scratch_;
};

}  // namespace swarm::robot
