#include "launch/one_process.h"

#include <stdexcept>

#include "checkpoint.pb.h"
#include "robot_node/state_codec.h"
#include "robot_state.pb.h"
#include "world_state.pb.h"

namespace swarm::launch {
namespace {

uint64_t fnv1a(const std::string& bytes, uint64_t h) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001B3ull;
  }
  return h;
}

void save_message(const GossipMessage& m, proto::GossipMessageState* out) {
  out->set_kind(static_cast<uint32_t>(m.kind));
  out->set_sender(m.sender);
  out->set_destination(m.destination);
  out->set_exchange_id(m.exchange_id);
  out->set_sent_tick(m.sent_tick);
  for (const auto& item : m.items) {
    auto* pi = out->add_items();
    pi->set_robot_id(item.robot_id);
    pi->set_timestamp(item.timestamp);
    for (const auto& g : item.population) robot::save_genome(g, pi->add_population());
  }
}

GossipMessage load_message(const proto::GossipMessageState& in) {
  GossipMessage m;
  m.kind = in.kind() == 1 ? GossipKind::kReply : GossipKind::kRequest;
  m.sender = in.sender();
  m.destination = in.destination();
  m.exchange_id = in.exchange_id();
  m.sent_tick = in.sent_tick();
  for (const auto& pi : in.items()) {
    CacheItem item;
    item.robot_id = pi.robot_id();
    item.timestamp = pi.timestamp();
    std::vector<GenomeRecord> genomes;
    for (const auto& pg : pi.population()) genomes.push_back(robot::load_genome(pg));
    item.population = Population(std::move(genomes));
    m.items.push_back(std::move(item));
  }
  return m;
}

void save_monitor(const monitor::SwarmMetrics::State& s, proto::MonitorState* out) {
  out->mutable_last_fitness()->Assign(s.last_fitness.begin(), s.last_fitness.end());
  out->mutable_last_tau()->Assign(s.last_tau.begin(), s.last_tau.end());
  out->mutable_cache_fill()->Assign(s.cache_fill.begin(), s.cache_fill.end());
  out->mutable_gossip_sent()->Assign(s.gossip_sent.begin(), s.gossip_sent.end());
  out->mutable_gossip_received()->Assign(s.gossip_received.begin(), s.gossip_received.end());
  out->mutable_gossip_rejected()->Assign(s.gossip_rejected.begin(), s.gossip_rejected.end());
  out->set_integral(s.integral);
  out->set_integral_tick(s.integral_tick);
  out->set_next_sample(s.next_sample);
  out->set_last_plants_total(s.last_plants_total);
  out->set_evaluations(s.evaluations);
  for (size_t i = 0; i < s.samples.size(); ++i) {
    const auto& x = s.samples[i];
    auto* p = out->add_samples();
    p->set_tick(x.tick);
    p->set_season(x.season);
    p->set_fitness(x.fitness);
    p->set_fitness_w(x.fitness_w);
    p->set_mean_tau(x.mean_tau);
    p->mutable_tau_hist()->Assign(x.tau_hist.begin(), x.tau_hist.end());
    p->set_plants_per_tick(x.plants_per_tick);
    p->set_robots_present(x.robots_present);
    p->set_mean_cache_fill(x.mean_cache_fill);
    p->set_gossip_sent(x.gossip_sent);
    p->set_gossip_received(x.gossip_received);
    p->set_gossip_rejected(x.gossip_rejected);
    p->set_evaluations(x.evaluations);
    p->set_integral(s.integral_at_sample[i]);
  }
}

std::string load_monitor(const proto::MonitorState& in, size_t robots,
                         monitor::SwarmMetrics::State* s) {
  if (static_cast<size_t>(in.last_fitness_size()) != robots ||
      static_cast<size_t>(in.last_tau_size()) != robots ||
      static_cast<size_t>(in.cache_fill_size()) != robots ||
      static_cast<size_t>(in.gossip_sent_size()) != robots ||
      static_cast<size_t>(in.gossip_received_size()) != robots ||
      static_cast<size_t>(in.gossip_rejected_size()) != robots) {
    return "monitor state is for another robot count";
  }
  s->last_fitness.assign(in.last_fitness().begin(), in.last_fitness().end());
  s->last_tau.assign(in.last_tau().begin(), in.last_tau().end());
  s->cache_fill.assign(in.cache_fill().begin(), in.cache_fill().end());
  s->gossip_sent.assign(in.gossip_sent().begin(), in.gossip_sent().end());
  s->gossip_received.assign(in.gossip_received().begin(), in.gossip_received().end());
  s->gossip_rejected.assign(in.gossip_rejected().begin(), in.gossip_rejected().end());
  s->integral = in.integral();
  s->integral_tick = in.integral_tick();
  s->next_sample = in.next_sample();
  s->last_plants_total = in.last_plants_total();
  s->evaluations = in.evaluations();
  s->samples.clear();
  s->integral_at_sample.clear();
  for (const auto& p : in.samples()) {
    monitor::Sample x;
    x.tick = p.tick();
    x.season = p.season();
    x.fitness = p.fitness();
    x.fitness_w = p.fitness_w();
    x.mean_tau = p.mean_tau();
    if (p.tau_hist_size() != monitor::kTauBins) return "monitor sample has a bad histogram";
    std::copy(p.tau_hist().begin(), p.tau_hist().end(), x.tau_hist.begin());
    x.plants_per_tick = p.plants_per_tick();
    x.robots_present = p.robots_present();
    x.mean_cache_fill = p.mean_cache_fill();
    x.gossip_sent = p.gossip_sent();
    x.gossip_received = p.gossip_received();
    x.gossip_rejected = p.gossip_rejected();
    x.evaluations = p.evaluations();
    s->samples.push_back(x);
    s->integral_at_sample.push_back(p.integral());
  }
  return "";
}

// Every robot starts knowing every other one's id, as DDS discovery would
// tell it; newscast contacts them while its cache is not full.
std::vector<uint32_t> seed_peers(uint32_t self, uint32_t n) {
  std::vector<uint32_t> peers;
  for (uint32_t i = 0; i < n; ++i) {
    if (i != self) peers.push_back(i);
  }
  return peers;
}

}  // namespace

OneProcessSwarm::OneProcessSwarm(const Setup& setup, monitor::RunOutputs* out)
    : setup_(setup),
      world_(setup.world),
      world_node_(&world_, &bus_, /*all_present=*/true),
      monitor_(static_cast<uint32_t>(setup.world.robot_count), setup.metrics, setup.phases, out) {
  const auto& f = setup.faults;
  const bool faults = f.loss > 0 || f.gilbert_elliott || f.delay > 0 || f.duplicate > 0;
  if (faults) faulty_ = std::make_unique<FaultyRadio>(radio_, f, setup.seed);
  Radio* radio = nullptr;
  if (setup.gossip) radio = faults ? static_cast<Radio*>(faulty_.get()) : &radio_;

  const auto n = static_cast<uint32_t>(setup.world.robot_count);
  bus_.add(static_cast<MotorHandler*>(&world_node_));
  for (uint32_t i = 0; i < n; ++i) {
    robots_.push_back(
        std::make_unique<robot::Robot>(i, setup.robot, setup.seed, radio, seed_peers(i, n)));
    robot_nodes_.push_back(std::make_unique<robot::RobotNode>(robots_.back().get(), &bus_));
    bus_.add(static_cast<FrameHandler*>(robot_nodes_.back().get()));
  }
  bus_.add(static_cast<ReportHandler*>(&monitor_));
  bus_.add(static_cast<StatusHandler*>(&monitor_));
}

void OneProcessSwarm::step() {
  world_node_.publish_frame();
  // The in-memory bus is synchronous: every robot has answered by now.
  world_node_.finish_tick();
}

uint64_t OneProcessSwarm::state_hash() const {
  uint64_t h = world_.state_hash();
  proto::RobotState rs;
  std::string bytes;
  for (const auto& r : robots_) {
    rs.Clear();
    r->save(&rs);
    rs.SerializeToString(&bytes);
    h = fnv1a(bytes, h);
  }
  return h;
}

void OneProcessSwarm::save(proto::Checkpoint* out) const {
  out->set_tick(world_.tick());
  *out->mutable_experiment() = effective_experiment(setup_);
  world_.save(out->mutable_world());
  for (const auto& r : robots_) r->save(out->add_robots());
  save_monitor(monitor_.state(), out->mutable_monitor());

  auto* rs = out->mutable_radio();
  const auto mem = radio_.state();
  for (const auto& e : mem.pending) {
    auto* m = rs->add_in_memory();
    m->set_sent_tick(e.sent_tick);
    m->set_seq(e.seq);
    save_message(e.msg, m->mutable_message());
  }
  rs->set_in_memory_seq(mem.seq);
  rs->set_in_memory_sent(mem.sent);
  if (faulty_) {
    const auto fs = faulty_->state();
    rs->mutable_fault_rng()->Assign(fs.rng.begin(), fs.rng.end());
    rs->set_fault_channel_bad(fs.bad);
    for (const auto& h : fs.held) {
      auto* m = rs->add_fault_held();
      m->set_release_tick(h.release);
      save_message(h.msg, m->mutable_message());
    }
    for (uint32_t d : fs.down) rs->add_fault_down(d);
    const auto& c = fs.counters;
    for (uint64_t v : {c.sent, c.dropped_loss, c.dropped_down, c.duplicated, c.forwarded,
                       c.delivered}) {
      rs->add_fault_counters(v);
    }
  }
}

std::string OneProcessSwarm::restore(const proto::Checkpoint& in) {
  if (in.robots_size() != static_cast<int>(robots_.size())) {
    return "checkpoint holds " + std::to_string(in.robots_size()) + " robots, the setup " +
           std::to_string(robots_.size());
  }
  if (auto why = world_.restore(in.world()); !why.empty()) return "world: " + why;
  for (size_t i = 0; i < robots_.size(); ++i) {
    if (auto why = robots_[i]->restore(in.robots(static_cast<int>(i))); !why.empty()) {
      return "robot " + std::to_string(i) + ": " + why;
    }
  }
  monitor::SwarmMetrics::State ms;
  if (auto why = load_monitor(in.monitor(), robots_.size(), &ms); !why.empty()) return why;
  // The monitor's view of world status is refreshed by the next tick's
  // status, before any sample can be taken.
  monitor_.restore(ms);

  const auto& rs = in.radio();
  InMemoryRadio::State mem;
  for (const auto& m : rs.in_memory()) {
    mem.pending.push_back({m.sent_tick(), m.seq(), load_message(m.message())});
  }
  mem.seq = rs.in_memory_seq();
  mem.sent = rs.in_memory_sent();
  radio_.restore(mem);
  if (faulty_) {
    FaultyRadio::State fs;
    if (rs.fault_rng_size() != 4 || rs.fault_counters_size() != 6) {
      return "checkpoint has no fault-wrapper state but the setup injects faults";
    }
    std::copy(rs.fault_rng().begin(), rs.fault_rng().end(), fs.rng.begin());
    fs.bad = rs.fault_channel_bad();
    for (const auto& m : rs.fault_held()) {
      fs.held.push_back({m.release_tick(), load_message(m.message())});
    }
    fs.down.insert(rs.fault_down().begin(), rs.fault_down().end());
    const auto& c = rs.fault_counters();
    fs.counters = {c[0], c[1], c[2], c[3], c[4], c[5]};
    faulty_->restore(fs);
  }
  return "";
}

}  // namespace swarm::launch
