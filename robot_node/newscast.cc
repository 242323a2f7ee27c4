#include "robot_node/newscast.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>

#include <spdlog/spdlog.h>

#include "robot_node/genome.h"
#include "robot_node/state_codec.h"
#include "robot_state.pb.h"

namespace swarm::robot {
namespace {

// Freshest first; robot ids are unique in a cache, so this is a total order
// (any sort gives the same result). A function object rather than a
// function, so that std::sort inlines it.
constexpr auto fresher = [](const CacheItem& a, const CacheItem& b) {
  if (a.timestamp != b.timestamp) return a.timestamp > b.timestamp;
  return a.robot_id < b.robot_id;
};

// Log the 1st, 10th, 100th, ... occurrence of a reason: once per reason in
// practice, with a reminder of the count if it keeps happening.
bool should_log(uint64_t count) {
  while (count >= 10 && count % 10 == 0) count /= 10;
  return count == 1;
}

}  // namespace

const char* reject_name(Reject r) {
  switch (r) {
    case Reject::kWrongDestination: return "wrong destination";
    case Reject::kFromSelf: return "claims to be from the receiver";
    case Reject::kBadSender: return "sender id out of range";
    case Reject::kBadKind: return "unknown message kind";
    case Reject::kFromFuture: return "sent tick in the future";
    case Reject::kTooManyItems: return "too many items";
    case Reject::kDuplicateItem: return "duplicate robot id among items";
    case Reject::kStaleReply: return "reply to no pending exchange";
    case Reject::kItemAboutSelf: return "item about the receiver";
    case Reject::kItemBadRobotId: return "item robot id out of range";
    case Reject::kItemFromFuture: return "item timestamp in the future";
    case Reject::kPopulationTooLarge: return "population too large";
    case Reject::kWrongGeneCount: return "wrong gene count";
    case Reject::kNonFinite: return "non-finite gene or fitness";
    case Reject::kOutOfRange: return "gene or fitness out of range";
    case Reject::kCount: break;
  }
  return "?";
}

uint64_t NewscastStats::messages_rejected() const {
  uint64_t n = 0;
  for (int i = 0; i < static_cast<int>(Reject::kItemAboutSelf); ++i) n += rejected[i];
  return n;
}

uint64_t NewscastStats::items_dropped() const {
  uint64_t n = 0;
  for (int i = static_cast<int>(Reject::kItemAboutSelf); i < kRejectCount; ++i) n += rejected[i];
  return n;
}

// The cache in gossip.h terms is a vector; we keep it at most c long and never
// reallocate it past c + max_message_items.
namespace {
// FNV-1a over the limits check_population applies, forced non-zero.
uint64_t limits_fingerprint(const NewscastDef& d, const GeneSpace& s) {
  uint64_t h = 0xCBF29CE484222325ull;
  auto mix = [&h](const void* p, size_t n) {
    for (size_t i = 0; i < n; ++i) {
      h ^= static_cast<const unsigned char*>(p)[i];
      h *= 0x100000001B3ull;
    }
  };
  const int genes = kGeneCount;
  mix(&genes, sizeof genes);
  mix(&d.max_population, sizeof d.max_population);
  mix(&d.max_fitness, sizeof d.max_fitness);
  mix(&s.weight_max, sizeof s.weight_max);
  mix(&s.sigma_min, sizeof s.sigma_min);
  mix(&s.sigma_max, sizeof s.sigma_max);
  return h | 1;
}
}  // namespace

Newscast::Newscast(uint32_t self, const NewscastDef& def, const GeneSpace& genes, uint64_t seed,
                   std::vector<uint32_t> seed_peers)
    : self_(self),
      def_(def),
      genes_(genes),
      limits_(limits_fingerprint(def, genes)),
      rng_(seed, 0) {
  for (uint32_t p : seed_peers) {
    if (p != self_ && std::find(seed_peers_.begin(), seed_peers_.end(), p) == seed_peers_.end()) {
      seed_peers_.push_back(p);
    }
  }
  cache_.reserve(def_.cache_size + def_.max_message_items);
}

void Newscast::count_reject(Reject r, uint32_t from) {
  const uint64_t n = ++stats_.rejected[static_cast<int>(r)];
  if (!should_log(n)) return;
  // Stale replies are normal under loss, delay and duplication.
  const auto level = r == Reject::kStaleReply ? spdlog::level::debug : spdlog::level::warn;
  spdlog::log(level, "newscast robot {}: {} {} from {} ({}{})", self_,
              is_item_level(r) ? "dropped item:" : "rejected message:", reject_name(r), from,
              n, n == 1 ? " time, logged at 1, 10, 100, ..." : " times");
}

Reject Newscast::check_envelope(const GossipMessage& m, uint64_t now) {
  if (m.destination != self_) return Reject::kWrongDestination;
  if (m.sender == self_) return Reject::kFromSelf;
  if (m.sender > def_.max_robot_id) return Reject::kBadSender;
  if (m.kind != GossipKind::kRequest && m.kind != GossipKind::kReply) return Reject::kBadKind;
  if (m.sent_tick > now + def_.future_tolerance) return Reject::kFromFuture;
  if (m.items.size() > def_.max_message_items) return Reject::kTooManyItems;
  // Duplicate robot ids: pairwise for the usual few dozen items (cheaper
  // than sorting a copy), by sorting beyond.
  if (m.items.size() <= 32) {
    for (size_t a = 1; a < m.items.size(); ++a) {
      for (size_t b = 0; b < a; ++b) {
        if (m.items[a].robot_id == m.items[b].robot_id) return Reject::kDuplicateItem;
      }
    }
  } else {
    ids_scratch_.clear();
    for (const CacheItem& it : m.items) ids_scratch_.push_back(it.robot_id);
    std::sort(ids_scratch_.begin(), ids_scratch_.end());
    if (std::adjacent_find(ids_scratch_.begin(), ids_scratch_.end()) != ids_scratch_.end()) {
      return Reject::kDuplicateItem;
    }
  }
  if (m.kind == GossipKind::kReply &&
      !(pending_ && m.exchange_id == pending_exchange_id_ && m.sender == pending_peer_)) {
    return Reject::kStaleReply;
  }
  return kOk;
}

Reject Newscast::check_population(const CacheItem& item) const {
  // A population already found valid under the same limits (by this robot or
  // another one in this process) is not checked again.
  if (item.population.validated_for(limits_)) return kOk;
  const Reject r = check_population_genes(item);
  if (r == kOk) item.population.mark_validated(limits_);
  return r;
}

Reject Newscast::check_population_genes(const CacheItem& item) const {
  if (item.population.size() > def_.max_population) return Reject::kPopulationTooLarge;
  for (const GenomeRecord& g : item.population) {
    switch (check_genes(genes_, def_.max_fitness, g.genes, g.fitness)) {
      case GeneCheck::kGenesOk: break;
      case GeneCheck::kWrongGeneCount: return Reject::kWrongGeneCount;
      case GeneCheck::kNonFinite: return Reject::kNonFinite;
      case GeneCheck::kOutOfRange: return Reject::kOutOfRange;
    }
  }
  return kOk;
}

void Newscast::merge(std::vector<CacheItem>& items, uint64_t now) {
  bool changed = false;
  const size_t old_n = cache_.size();
  replaced_scratch_.assign(old_n, 0);
  // Where each robot's item sits in the cache, for the lookups below (a
  // linear search per item was half of merge's time). Filled here and
  // emptied again at the end, so it holds no state between calls.
  auto slot = [this](uint32_t robot) -> int32_t& {
    if (robot >= slot_scratch_.size()) slot_scratch_.resize(robot + 1, -1);
    return slot_scratch_[robot];
  };
  for (size_t x = 0; x < old_n; ++x) slot(cache_[x].robot_id) = static_cast<int32_t>(x);
  for (CacheItem& it : items) {
    Reject r = kOk;
    if (it.robot_id == self_) {
      r = Reject::kItemAboutSelf;
    } else if (it.robot_id > def_.max_robot_id) {
      r = Reject::kItemBadRobotId;
    } else if (it.timestamp > now + def_.future_tolerance) {
      r = Reject::kItemFromFuture;
    }
    if (r != kOk) {
      count_reject(r, it.robot_id);
      continue;
    }
    if (def_.max_item_age != 0 && it.timestamp + def_.max_item_age < now) continue;  // too old
    int32_t& same = slot(it.robot_id);
    // Not fresher than what we hold: ignored, and not inspected further.
    if (same >= 0 && cache_[same].timestamp >= it.timestamp) continue;
    if (r = check_population(it); r != kOk) {
      count_reject(r, it.robot_id);
      continue;
    }
    if (same >= 0) {
      cache_[same] = std::move(it);
      replaced_scratch_[same] = 1;
    } else {
      same = static_cast<int32_t>(cache_.size());
      cache_.push_back(std::move(it));
    }
    ++stats_.items_merged;
    changed = true;
  }
  for (const CacheItem& c : cache_) slot_scratch_[c.robot_id] = -1;
  if (!changed) return;
  // The cache was sorted before this merge; its items not replaced still
  // are. Sort only the new and replaced ones and merge the two runs: the
  // order is total, so this is exactly what sorting the whole cache gives,
  // at a fraction of the cost (sorting was a third of newscast's time).
  fresh_scratch_.clear();
  size_t kept = 0;
  for (size_t x = 0; x < cache_.size(); ++x) {
    if (x >= old_n || replaced_scratch_[x]) {
      fresh_scratch_.push_back(std::move(cache_[x]));
    } else {
      if (kept != x) cache_[kept] = std::move(cache_[x]);
      ++kept;
    }
  }
  cache_.resize(kept);
  std::sort(fresh_scratch_.begin(), fresh_scratch_.end(), fresher);
  merged_scratch_.clear();
  std::merge(std::make_move_iterator(cache_.begin()), std::make_move_iterator(cache_.end()),
             std::make_move_iterator(fresh_scratch_.begin()),
             std::make_move_iterator(fresh_scratch_.end()), std::back_inserter(merged_scratch_),
             fresher);
  if (merged_scratch_.size() > def_.cache_size) merged_scratch_.resize(def_.cache_size);
  cache_.swap(merged_scratch_);
  fresh_scratch_.clear();
  merged_scratch_.clear();
}

void Newscast::build(GossipKind kind, uint32_t to, uint64_t exchange_id, uint64_t now,
                     const Population& own, std::vector<GossipMessage>& out) const {
  GossipMessage& m = out.emplace_back();
  m.kind = kind;
  m.sender = self_;
  m.destination = to;
  m.exchange_id = exchange_id;
  m.sent_tick = now;
  m.items.reserve(cache_.size() + 1);
  for (const CacheItem& c : cache_) {
    if (c.robot_id != to) m.items.push_back(c);  // the peer would drop its own item
  }
  m.items.push_back(CacheItem{self_, now, own});
}

void Newscast::on_message(GossipMessage&& msg, uint64_t now, const Population& own,
                          std::vector<GossipMessage>& out) {
  ++stats_.received;
  if (Reject r = check_envelope(msg, now); r != kOk) {
    count_reject(r, msg.sender);
    return;
  }
  ++stats_.accepted;
  if (msg.kind == GossipKind::kRequest) {
    // Answer with our cache as it was before hearing from the requester.
    build(GossipKind::kReply, msg.sender, msg.exchange_id, now, own, out);
    ++stats_.replies_sent;
  } else {
    pending_ = false;
    ++stats_.exchanges_completed;
  }
  merge(msg.items, now);
}

void Newscast::tick(uint64_t now, const Population& own, std::vector<GossipMessage>& out) {
  if (!scheduled_) {
    // Stagger: first exchange at a random phase within the first period.
    next_exchange_tick_ = now + rng_.below(def_.period);
    scheduled_ = true;
  }
  if (pending_ && now >= pending_deadline_) {
    pending_ = false;
    ++stats_.exchanges_timed_out;
  }
  if (now < next_exchange_tick_) return;
  while (next_exchange_tick_ <= now) next_exchange_tick_ += def_.period;  // keep the phase

  if (def_.max_item_age != 0) {
    const auto old = [&](const CacheItem& c) { return c.timestamp + def_.max_item_age < now; };
    const size_t before = cache_.size();
    cache_.erase(std::remove_if(cache_.begin(), cache_.end(), old), cache_.end());
    stats_.items_aged_out += before - cache_.size();
  }

  // While the cache is not full, contact a seed peer (from the seed list or
  // discovery) with probability 1 - fill/c instead of a cached one. Using
  // seeds only while the cache is empty made the first contacts alone decide
  // connectivity: 10 robots seeded with all others settled into closed groups
  // of 2-4 that never learnt of each other.
  uint32_t peer;
  // With a full cache, only with probability seed_contact (0: never, as
  // specified; no draw then, so the default draws nothing more).
  const bool use_seed =
      !seed_peers_.empty() &&
      (cache_.empty() ||
       (cache_.size() < def_.cache_size &&
        rng_.uniform() >= static_cast<double>(cache_.size()) / def_.cache_size) ||
       (cache_.size() >= def_.cache_size && def_.seed_contact > 0 && rng_.uniform() < def_.seed_contact));
  if (use_seed) {
    peer = seed_peers_[rng_.below(static_cast<uint32_t>(seed_peers_.size()))];
  } else if (!cache_.empty()) {
    peer = cache_[rng_.below(static_cast<uint32_t>(cache_.size()))].robot_id;
  } else {
    return;  // nobody known yet: wait to be contacted
  }
  if (pending_) ++stats_.exchanges_timed_out;  // only when reply_timeout >= period
  pending_ = true;
  pending_exchange_id_ = (static_cast<uint64_t>(self_) << 40) | next_exchange_serial_++;
  pending_peer_ = peer;
  pending_deadline_ = now + def_.reply_timeout;
  build(GossipKind::kRequest, peer, pending_exchange_id_, now, own, out);
  ++stats_.requests_sent;
  ++stats_.exchanges_started;
}

void Newscast::save(proto::NewscastState* out) const {
  out->Clear();
  for (const CacheItem& c : cache_) save_item(c, out->add_cache());
  for (uint64_t w : rng_.state()) out->add_rng(w);
  out->set_scheduled(scheduled_);
  out->set_next_exchange_tick(next_exchange_tick_);
  out->set_next_exchange_serial(next_exchange_serial_);
  out->set_pending(pending_);
  out->set_pending_exchange_id(pending_exchange_id_);
  out->set_pending_peer(pending_peer_);
  out->set_pending_deadline(pending_deadline_);
  for (uint32_t p : seed_peers_) out->add_seed_peers(p);
  proto::NewscastCounters* k = out->mutable_counters();
  k->set_requests_sent(stats_.requests_sent);
  k->set_replies_sent(stats_.replies_sent);
  k->set_received(stats_.received);
  k->set_accepted(stats_.accepted);
  k->set_exchanges_started(stats_.exchanges_started);
  k->set_exchanges_completed(stats_.exchanges_completed);
  k->set_exchanges_timed_out(stats_.exchanges_timed_out);
  k->set_items_merged(stats_.items_merged);
  k->set_items_aged_out(stats_.items_aged_out);
  for (uint64_t n : stats_.rejected) k->add_rejected(n);
}

std::string Newscast::restore(const proto::NewscastState& in) {
  if (in.rng_size() != 4) return "newscast: rng must have 4 words";
  Rng::State st;
  for (int i = 0; i < 4; ++i) st[i] = in.rng(i);
  if (st[0] == 0 && st[1] == 0 && st[2] == 0 && st[3] == 0) return "newscast: rng state is all zero";
  if (in.cache_size() > static_cast<int>(def_.cache_size)) return "newscast: cache larger than cache_size";
  std::vector<CacheItem> cache;
  for (const proto::CacheItemState& s : in.cache()) {
    CacheItem c = load_item(s);
    if (c.robot_id == self_) return "newscast: cache holds an item about this robot";
    if (c.robot_id > def_.max_robot_id) return "newscast: cache item robot id out of range";
    if (check_population(c) != kOk) {
      return "newscast: cache item about robot " + std::to_string(c.robot_id) + ": " +
             reject_name(check_population(c));
    }
    for (const CacheItem& prev : cache) {
      if (prev.robot_id == c.robot_id) return "newscast: two cache items about one robot";
    }
    cache.push_back(std::move(c));
  }
  const proto::NewscastCounters& k = in.counters();
  if (k.rejected_size() != 0 && k.rejected_size() != kRejectCount) {
    return "newscast: counters.rejected must have " + std::to_string(kRejectCount) + " entries";
  }
  // Commit.
  cache_ = std::move(cache);
  std::sort(cache_.begin(), cache_.end(), fresher);
  rng_.set_state(st);
  scheduled_ = in.scheduled();
  next_exchange_tick_ = in.next_exchange_tick();
  next_exchange_serial_ = in.next_exchange_serial();
  pending_ = in.pending();
  pending_exchange_id_ = in.pending_exchange_id();
  pending_peer_ = in.pending_peer();
  pending_deadline_ = in.pending_deadline();
  seed_peers_.clear();
  for (uint32_t p : in.seed_peers()) {
    if (p != self_) seed_peers_.push_back(p);
  }
  stats_ = NewscastStats{};
  stats_.requests_sent = k.requests_sent();
  stats_.replies_sent = k.replies_sent();
  stats_.received = k.received();
  stats_.accepted = k.accepted();
  stats_.exchanges_started = k.exchanges_started();
  stats_.exchanges_completed = k.exchanges_completed();
  stats_.exchanges_timed_out = k.exchanges_timed_out();
  stats_.items_merged = k.items_merged();
  stats_.items_aged_out = k.items_aged_out();
  for (int i = 0; i < k.rejected_size(); ++i) stats_.rejected[i] = k.rejected(i);
  return "";
}

}  // namespace swarm::robot
