#include "core/radio_faults.h"

#include <utility>

namespace swarm {

FaultyRadio::FaultyRadio(Radio& inner, FaultDef def, uint64_t seed)
    : inner_(inner), def_(def), rng_(seed, Rng::kRadioFaultStream) {}

void FaultyRadio::set_down(uint32_t node, bool down) {
  if (down) {
    down_.insert(node);
  } else {
    down_.erase(node);
  }
}

FaultyRadio::State FaultyRadio::state() const {
  State s;
  s.rng = rng_.state();
  s.bad = bad_;
  s.down = down_;
  for (const auto& [node, q] : held_) s.held.insert(s.held.end(), q.begin(), q.end());
  s.counters = counters_;
  return s;
}

void FaultyRadio::restore(State s) {
  rng_.set_state(s.rng);
  bad_ = std::move(s.bad);
  down_ = std::move(s.down);
  held_.clear();
  for (Held& h : s.held) held_[h.msg.destination].push_back(std::move(h));
  counters_ = s.counters;
}

bool FaultyRadio::partitioned(uint32_t a, uint32_t b, uint64_t now) const {
  for (const FaultDef::Partition& p : def_.partitions) {
    if (now >= p.from_tick && now < p.to_tick && a % p.groups != b % p.groups) return true;
  }
  return false;
}

bool FaultyRadio::lose_one(uint32_t sender) {
  bool lost = false;
  if (def_.gilbert_elliott) {
    // Step the sender's channel, then lose with the loss rate of its new state.
    const auto it = bad_.find(sender);
    const bool was_bad = it != bad_.end();
    const bool bad = was_bad ? !rng_.bernoulli(def_.p_bad_to_good) : rng_.bernoulli(def_.p_good_to_bad);
    if (bad && !was_bad) bad_.insert(sender);
    if (!bad && was_bad) bad_.erase(it);
    lost = rng_.bernoulli(bad ? def_.loss_in_bad : def_.loss_in_good);
  }
  if (def_.loss > 0.0 && rng_.bernoulli(def_.loss)) lost = true;
  return lost;
}

void FaultyRadio::send(GossipMessage msg, uint64_t now) {
  ++counters_.sent;
  if (is_down(msg.sender) || is_down(msg.destination)) {
    ++counters_.dropped_down;
    return;
  }
  if (partitioned(msg.sender, msg.destination, now)) {
    ++counters_.dropped_partition;
    return;
  }
  if (lose_one(msg.sender)) {
    ++counters_.dropped_loss;
    return;
  }
  // Decided before the forward, so that only a duplicated message is copied
  // (the draw uses this wrapper's own stream: its place changes nothing).
  const bool duplicate = def_.duplicate > 0.0 && rng_.bernoulli(def_.duplicate);
  if (duplicate) inner_.send(msg, now);
  inner_.send(std::move(msg), now);
  ++counters_.forwarded;
  if (duplicate) {
    ++counters_.forwarded;
    ++counters_.duplicated;
  }
}

void FaultyRadio::receive(uint32_t node, uint64_t now, std::vector<GossipMessage>& out) {
  scratch_.clear();
  inner_.receive(node, now, scratch_);
  if (is_down(node)) {
    auto it = held_.find(node);
    if (it != held_.end()) {
      counters_.dropped_down += it->second.size();
      held_.erase(it);
    }
    counters_.dropped_down += scratch_.size();
    scratch_.clear();
    return;
  }
  if (def_.delay == 0 && def_.reorder == 0.0 && held_.empty()) {
    counters_.delivered += scratch_.size();
    for (GossipMessage& m : scratch_) out.push_back(std::move(m));
    scratch_.clear();
    return;
  }
  std::vector<Held>& q = held_[node];
  for (GossipMessage& m : scratch_) {
    uint64_t release = now + def_.delay;
    if (def_.reorder > 0.0 && rng_.bernoulli(def_.reorder)) {
      release += 1 + rng_.below(static_cast<uint32_t>(def_.reorder_max_ticks));
      ++counters_.reordered;
    }
    q.push_back(Held{release, std::move(m)});
  }
  scratch_.clear();
  // Release the ready ones in arrival order. Without reordering they form a
  // prefix (release ticks are non-decreasing); with it, the rest keep their
  // order behind.
  size_t kept = 0;
  uint64_t n = 0;
  for (size_t k = 0; k < q.size(); ++k) {
    if (q[k].release <= now) {
      out.push_back(std::move(q[k].msg));
      ++n;
    } else {
      if (kept != k) q[kept] = std::move(q[k]);
      ++kept;
    }
  }
  counters_.delivered += n;
  q.resize(kept);
  if (q.empty()) held_.erase(node);
}

}  // namespace swarm
