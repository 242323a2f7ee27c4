#include "launch/one_process.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <stdexcept>

#include "checkpoint.pb.h"
#include "monitor/metrics_codec.h"
#include "robot_node/mind_view.h"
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

OneProcessSwarm::OneProcessSwarm(const experiment::Setup& setup, monitor::RunOutputs* out)
    : setup_(setup),
      world_(setup.world),
      world_node_(&world_, &bus_, /*all_present=*/true),
      monitor_(static_cast<uint32_t>(setup.world.robot_count), setup.metrics, setup.world.schedule, out) {
  // Honest reports only, so every check holds here: the same checks as
  // over DDS, and a test that no honest report is ever refused.
  monitor_.set_report_limits(experiment::report_limits(setup));
  const auto n = static_cast<uint32_t>(setup.world.robot_count);
  if (auto why = plan_crashes(setup.crashes, n, setup.seed, &crash_plan_); !why.empty()) {
    throw std::invalid_argument(why);
  }
  // A killed robot's radio is down: the fault wrapper does that.
  const bool faults = setup.faults.any() || !crash_plan_.empty();
  if (faults) faulty_ = std::make_unique<FaultyRadio>(radio_, setup.faults, setup.seed);
  Radio* radio = nullptr;
  if (setup.gossip) radio = faults ? static_cast<Radio*>(faulty_.get()) : &radio_;

  // The last tick each killed robot dies at: its snapshots stop there.
  std::map<uint32_t, uint64_t> last_crash;
  for (const auto& e : crash_plan_) {
    for (uint32_t id : e.ids) last_crash[id] = std::max(last_crash[id], e.at_tick);
  }
  bus_.add(static_cast<MotorHandler*>(&world_node_));
  frame_handler_.swarm = this;
  bus_.add(static_cast<FrameHandler*>(&frame_handler_));
  if (!crash_plan_.empty()) up_.assign(n, 1);
  for (uint32_t i = 0; i < n; ++i) {
    robots_.push_back(
        std::make_unique<robot::Robot>(i, setup.robot, setup.seed, radio, seed_peers(i, n)));
    robot_nodes_.push_back(std::make_unique<robot::RobotNode>(robots_.back().get(), &bus_));
    if (const auto it = last_crash.find(i); it != last_crash.end()) {
      // As a robot_node checkpoints at every evaluation end: what a
      // restart finds. Before the first, the robot's first state.
      robots_[i]->save(&snapshots_[i]);
      robot_nodes_[i]->before_report = [this, i, until = it->second](const EvaluationReport& r) {
        if (r.tick >= until) return;
        snapshots_[i].Clear();
        robots_[i]->save(&snapshots_[i]);
      };
    }
  }
  bus_.add(static_cast<ReportHandler*>(&monitor_));
  bus_.add(static_cast<StatusHandler*>(&monitor_));
}

void OneProcessSwarm::apply_crashes(uint64_t tick) {
  for (const auto& e : crash_plan_) {
    if (e.at_tick == tick) {
      spdlog::info("{}", describe(e));
      for (uint32_t id : e.ids) {
        up_[id] = 0;
        faulty_->set_down(id, true);
      }
    } else if (e.restart_tick == tick) {
      for (uint32_t id : e.ids) {
        // What was on its way to the dead robot is lost with it.
        faulty_->receive(id, tick, drained_);
        drained_.clear();
        if (auto why = robots_[id]->restore(snapshots_.at(id)); !why.empty()) {
          throw std::logic_error("robot " + std::to_string(id) + " cannot restart: " + why);
        }
        faulty_->set_down(id, false);
        up_[id] = 1;
      }
    }
  }
}

void OneProcessSwarm::Robots::on_frame(const Frame& f) {
  begun.clear();
  controllers.clear();
  sensors.clear();
  for (size_t i = 0; i < swarm->robot_nodes_.size(); ++i) {
    if (swarm->down(i)) continue;
    robot::RobotNode* node = swarm->robot_nodes_[i].get();
    if (!node->begin_frame(f)) continue;
    begun.push_back(node);
    controllers.push_back(&node->robot().controller());
    sensors.push_back(&f.sensors[node->robot().id()]);
  }
  motors.resize(begun.size());
  batch.act(controllers, sensors, motors);
  for (size_t k = 0; k < begun.size(); ++k) begun[k]->answer(motors[k]);
}

void OneProcessSwarm::step() {
  if (!crash_plan_.empty()) apply_crashes(world_.tick());
  world_node_.publish_frame();
  // The in-memory bus is synchronous: every robot has answered by now.
  world_node_.finish_tick();
}

ArenaView OneProcessSwarm::view() const {
  ArenaView v = world::arena_view(world_, false);
  v.minds.reserve(robots_.size());
  for (const auto& r : robots_) v.minds.push_back(robot::mind_of(*r));
  return v;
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
  *out->mutable_experiment() = experiment::effective_experiment(setup_);
  world_.save(out->mutable_world());
  for (const auto& r : robots_) r->save(out->add_robots());
  monitor::save_metrics(monitor_.state(), out->mutable_monitor());
  for (const auto& [id, state] : snapshots_) {
    auto* c = out->add_crash_snapshots();
    c->set_robot(id);
    *c->mutable_state() = state;
  }

  auto* rs = out->mutable_radio();
  const auto mem = radio_.state();
  for (const auto& e : mem.pending) {
    auto* m = rs->add_in_memory();
    m->set_sent_tick(e.sent_tick);
    m->set_seq(e.seq);
    robot::save_message(e.msg, m->mutable_message());
  }
  rs->set_in_memory_seq(mem.seq);
  rs->set_in_memory_sent(mem.sent);
  if (faulty_) {
    const auto fs = faulty_->state();
    rs->mutable_fault_rng()->Assign(fs.rng.begin(), fs.rng.end());
    rs->mutable_fault_channel_bad()->Assign(fs.bad.begin(), fs.bad.end());
    for (const auto& h : fs.held) {
      auto* m = rs->add_fault_held();
      m->set_release_tick(h.release);
      robot::save_message(h.msg, m->mutable_message());
    }
    for (uint32_t d : fs.down) rs->add_fault_down(d);
    const auto& c = fs.counters;
    // The last two came later: a checkpoint with the first six still loads.
    for (uint64_t v : {c.sent, c.dropped_loss, c.dropped_down, c.duplicated, c.forwarded,
                       c.delivered, c.dropped_partition, c.reordered}) {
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
  if (in.crash_snapshots_size() != static_cast<int>(snapshots_.size())) {
    return "checkpoint holds " + std::to_string(in.crash_snapshots_size()) + " crash snapshots, the setup kills " +
           std::to_string(snapshots_.size()) + " robots";
  }
  for (const auto& c : in.crash_snapshots()) {
    const auto it = snapshots_.find(c.robot());
    if (it == snapshots_.end()) return "checkpoint holds a crash snapshot of robot " + std::to_string(c.robot());
    it->second = c.state();
  }
  // Saved after a step: the crashes of the ticks before this one are done,
  // those of this tick are the next step's.
  for (size_t i = 0; i < up_.size(); ++i) {
    const uint64_t t = world_.tick();
    up_[i] = t == 0 || !down_at(crash_plan_, static_cast<uint32_t>(i), t - 1);
  }
  monitor::SwarmMetrics::State ms;
  if (auto why = monitor::load_metrics(in.monitor(), robots_.size(), &ms); !why.empty()) return why;
  // The monitor's view of world status is refreshed by the next tick's
  // status, before any sample can be taken.
  monitor_.restore(ms);

  const auto& rs = in.radio();
  InMemoryRadio::State mem;
  for (const auto& m : rs.in_memory()) {
    mem.pending.push_back({m.sent_tick(), m.seq(), robot::load_message(m.message())});
  }
  mem.seq = rs.in_memory_seq();
  mem.sent = rs.in_memory_sent();
  radio_.restore(mem);
  if (faulty_) {
    FaultyRadio::State fs;
    if (rs.fault_rng_size() != 4 || (rs.fault_counters_size() != 6 && rs.fault_counters_size() != 8)) {
      return "checkpoint has no fault-wrapper state but the setup injects faults";
    }
    std::copy(rs.fault_rng().begin(), rs.fault_rng().end(), fs.rng.begin());
    fs.bad.insert(rs.fault_channel_bad().begin(), rs.fault_channel_bad().end());
    for (const auto& m : rs.fault_held()) {
      fs.held.push_back({m.release_tick(), robot::load_message(m.message())});
    }
    fs.down.insert(rs.fault_down().begin(), rs.fault_down().end());
    const auto& c = rs.fault_counters();
    fs.counters.sent = c[0];
    fs.counters.dropped_loss = c[1];
    fs.counters.dropped_down = c[2];
    fs.counters.duplicated = c[3];
    fs.counters.forwarded = c[4];
    fs.counters.delivered = c[5];
    if (c.size() == 8) {
      fs.counters.dropped_partition = c[6];
      fs.counters.reordered = c[7];
    }
    faulty_->restore(fs);
  }
  return "";
}

}  // namespace swarm::launch
