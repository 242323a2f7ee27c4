#include "robot_node/robot_process.h"

#include <spdlog/spdlog.h>

#include <filesystem>
#include <optional>
#include <ostream>

#include "robot_node/robot.h"
#include "robot_node/robot_checkpoint.h"
#include "robot_node/robot_node.h"
#include "robot_node/world_watch.h"
#include "util/text.h"

namespace swarm::robot {
namespace {

constexpr int64_t kMs = 1'000'000;  // nanoseconds

// The ticks of the world's frames as they come (on the link's thread): the
// first, the latest, and how many frames.
struct FrameTicks : FrameHandler {
  std::atomic<uint64_t> first{UINT64_MAX}, last{0}, seen{0};
  void on_frame(const Frame& f) override {
    uint64_t none = UINT64_MAX;
    first.compare_exchange_strong(none, f.tick);
    if (f.tick > last) last = f.tick;
    ++seen;
  }
};

// In front of the node: the frame of a tick the plan has us dead at is our
// last.
struct CrashGate : FrameHandler {
  FrameHandler* node = nullptr;
  const std::vector<CrashEvent>* plan = nullptr;
  uint32_t id = 0;
  std::function<void()> die;
  void on_frame(const Frame& f) override {
    if (down_at(*plan, id, f.tick)) {
      spdlog::warn("killed by the experiment at tick {} (SIGKILL)", f.tick);
      spdlog::default_logger()->flush();
      die();
      return;  // a test's death: the process is gone
    }
    node->on_frame(f);
  }
};

// Frames come through the link's thread; this thread only watches for the
// end (50 robots polling at 10 Hz would be 1,000 wakeups a second), by the
// rules of robot_node/world_watch.h. False if the world is gone.
bool run_until_finished(NodeLink& link, const RobotNode& node, uint64_t ticks, double idle,
                        const std::atomic<bool>& stop, const std::function<void()>& each_second) {
  using V = WorldWatch::Verdict;
  const double t0 = link.now_s();
  double stats_at = -1.0;
  WorldWatch world(ticks, idle, 0.0);
  // The node is written on the link's thread: read it with the mutex held.
  const auto finished = [&] {
    std::lock_guard<std::mutex> lock(link.mutex());
    return node.finished();
  };
  while (!stop.load(std::memory_order_relaxed) && !finished()) {
    link.poll(500 * kMs);
    std::lock_guard<std::mutex> lock(link.mutex());
    const double now = link.now_s() - t0;
    const uint64_t frames = node.last_tick() == UINT64_MAX ? 0 : node.last_tick() + 1;
    if (now - stats_at >= 1.0) {
      stats_at = now;
      each_second();
    }
    switch (world.observe(frames, link.lockstep_matched() > 0, now)) {
      case V::kRunning:
        break;
      case V::kLastTickAnswered:
        spdlog::info("the world's final status did not come; the last tick was answered");
        return true;
      case V::kWorldGone:
        spdlog::warn("no frame for {} s: the world is gone", idle);
        return false;
    }
  }
  return true;
}

}  // namespace

RobotProcess::RobotProcess(const RobotProcessDef& def, NodeLink& link, RobotProcessEnv env)
    : def_(def), link_(link), env_(std::move(env)) {}

// Asks until the world answers the stage `ready`. False if it never does
// within the join bound (said on err) or we are stopped.
bool RobotProcess::join(Joiner& joiner, bool ready) {
  const double t0 = link_.now_s();
  while (!joiner.answered(ready) && !stopped()) {
    if (auto ask = joiner.due(ready, link_.now_s() - t0)) link_.publish_join(ask->nonce, ask->id, ask->ready);
    link_.poll(50 * kMs);
    if (link_.now_s() - t0 > def_.join_s) {
      *env_.err << "robot_node: no world server answered within " << def_.join_s << " s\n";
      return false;
    }
  }
  return !stopped();
}

// Waits until the world's frames have moved on by a tick from the first one
// seen. False if no frame came for the idle bound (the world is gone) or a
// stop was asked for.
bool RobotProcess::await_next_tick() {
  FrameTicks ticks;
  link_.add(static_cast<FrameHandler*>(&ticks));
  const NodeLink::HandlersGuard guard{link_};
  const double t0 = link_.now_s();
  while (!stopped() && link_.now_s() - t0 <= def_.idle_s) {
    link_.poll(20 * kMs);
    if (ticks.first != UINT64_MAX && ticks.last > ticks.first) return true;
  }
  return false;
}

RobotProcess::Rejoin RobotProcess::await_restart(uint32_t id) {
  FrameTicks ticks;
  link_.add(static_cast<FrameHandler*>(&ticks));
  const NodeLink::HandlersGuard guard{link_};
  bool said = false;
  uint64_t seen = 0;
  double heard = link_.now_s();
  while (!stopped()) {
    link_.poll(50 * kMs);
    if (ticks.seen != seen) {
      seen = ticks.seen;
      heard = link_.now_s();
      const auto* e = crash_at(def_.crashes, id, ticks.last);
      if (e == nullptr) return Rejoin::kNow;
      if (e->restart_tick == 0) return Rejoin::kNever;
      if (!said) spdlog::info("killed by the experiment at tick {}: back at tick {}", e->at_tick, e->restart_tick);
      said = true;
    } else if (link_.now_s() - heard > def_.idle_s) {
      return Rejoin::kWorldGone;
    }
  }
  return Rejoin::kStopped;
}

// Our motor writer and frame reader matched with the world's, both ways
// (the world checks its side too): a frame written before then is lost.
void RobotProcess::wait_lockstep_matched() {
  const double t0 = link_.now_s();
  while (!stopped() && link_.lockstep_matched() < 1 && link_.now_s() - t0 < def_.idle_s) link_.poll(10 * kMs);
}

int RobotProcess::refused(const Joiner& joiner) {
  *env_.err << "robot_node: " << joiner.why_refused() << "\n";
  return def_.id == Joiner::kAnyId ? 1 : 2;  // none free; bad --id
}

int RobotProcess::run() {
  const auto stopped_or = [this](int status) { return stopped() ? 130 : status; };
  // Claim our id (given, or granted for a random nonce), then discover the
  // swarm, then say ready.
  Joiner joiner(env_.new_nonce(), def_.id);
  link_.on_join_reply = [&joiner](uint64_t n, uint32_t id, bool ready) { joiner.on_reply(n, id, ready); };
  if (!join(joiner, false)) return stopped_or(1);
  const std::string robots_dir = def_.out_dir + "/robots";
  const bool has_checkpoint = def_.id != Joiner::kAnyId &&
                              std::filesystem::exists(RobotCheckpoint(robots_dir, def_.id, def_.checkpoint_every).path());
  for (int again = 0; again < 3 && joiner.refused() && has_checkpoint; ++again) {
    if (!await_next_tick()) return stopped_or(1);
    joiner = Joiner(env_.new_nonce(), def_.id);
    if (!join(joiner, false)) return stopped_or(1);
  }
  if (joiner.refused()) return refused(joiner);
  const uint32_t id = joiner.id();
  if (env_.on_id) env_.on_id(id);
  RobotCheckpoint checkpoint(robots_dir, id, def_.checkpoint_every);
  const bool restarting = std::filesystem::exists(checkpoint.path());
  if (!def_.crashes.empty() && restarting) {
    switch (await_restart(id)) {
      case Rejoin::kNow:
        break;
      case Rejoin::kNever:
        *env_.err << "robot_node: robot " << id << " was killed for good by the experiment; "
                  << util::exit_meaning(0) << "\n";
        return 0;
      case Rejoin::kWorldGone:
        *env_.err << "robot_node: no frame from the world for " << def_.idle_s << " s: the world is gone\n";
        return 1;
      case Rejoin::kStopped:
        return 130;
    }
  }
  // Restarted into a running swarm, a robot does not wait for its peers:
  // some may be dead (their writers never come), every second waited it is
  // absent while the world goes on, and newscast takes the gossip lost
  // while discovery completes as it takes any loss. (A wait of at most 5 s
  // outlasted a whole 40,000-tick test run of 6 robots on a fast machine.)
  std::unique_ptr<CountingRadio> radio;
  if (def_.gossip && env_.open_radio) radio = env_.open_radio(id, restarting ? 0.0 : def_.discovery_s);
  wait_lockstep_matched();
  if (!join(joiner, true)) return stopped_or(1);
  if (joiner.refused()) return refused(joiner);

  // Newscast learns its first peers as DDS discovery would: every id.
  std::vector<uint32_t> peers;
  for (uint32_t i = 0; i < def_.robots; ++i) {
    if (i != id) peers.push_back(i);
  }
  // The experiment's radio faults (partitions, bursts, delay, ...) wrap
  // the process's radio as they wrap the in-memory one
  // (docs/robustness.md); a restarted robot draws and counts its faults
  // afresh.
  std::unique_ptr<FaultyRadio> faulty;
  Radio* robot_radio = radio.get();
  if (radio && def_.faults.any()) {
    faulty = std::make_unique<FaultyRadio>(*radio, def_.faults, def_.seed ^ (0x9e3779b97f4a7c15ull * (id + 1ull)));
    robot_radio = faulty.get();
  }
  Robot robot(id, def_.robot, def_.seed, robot_radio, peers);
  RobotNode node(&robot, &link_);
  node.set_run_ticks(def_.ticks);
  link_.set_frame_slot(id);
  bool resumed = false;
  if (auto why = checkpoint.resume(&robot, &node, &resumed); !why.empty()) {
    *env_.err << "robot_node: " << why << "\n";
    return 1;
  }
  if (resumed) {
    if (node.last_report()) link_.publish(*node.last_report());  // it may never have left
    spdlog::info("resumed from checkpoint after {} evaluations", checkpoint.published());
  }
  // Called with the link's mutex held (frames are handled on its thread).
  node.before_report = [&](const EvaluationReport& r) {
    if (auto why = checkpoint.on_report(robot, r); !why.empty()) spdlog::error("checkpoint: {}", why);
  };
  const double t0 = link_.now_s();
  node.bound_ticks([this, t0] { return link_.now_s() - t0; });
  CrashGate gate;
  gate.node = &node;
  gate.plan = &def_.crashes;
  gate.id = id;
  gate.die = env_.die;
  link_.add(def_.crashes.empty() ? static_cast<FrameHandler*>(&node) : &gate);
  link_.add(static_cast<StatusHandler*>(&node));
  // Declared after the handlers, so destroyed before them, on every way
  // out: a frame dispatched on the link's thread into a node already
  // destroyed would write into freed memory.
  const NodeLink::HandlersGuard guard{link_};

  spdlog::info("robot {} running", id);
  // Our counters for the monitor's live line and swarm_inspect.
  const auto publish_stats = [&] {
    RobotStats s = node.stats(checkpoint.published());
    if (radio) {
      s.links = radio->links();
      s.radio_dropped = radio->dropped();
    }
    if (faulty) s.faults = faulty->counters();
    try {
      link_.publish(s);
    } catch (const std::exception& e) {
      spdlog::warn("robot stats not published: {}", e.what());
    }
  };
  const bool ended = run_until_finished(link_, node, def_.ticks, def_.idle_s, *env_.stop, publish_stats);
  // No frame reaches the node from here on: what follows reads its last
  // state on this thread alone (ThreadSanitizer, stop storm: the final
  // line read the node and the checkpoint while frames still came in).
  link_.clear_handlers();
  publish_stats();  // the final counts
  if (auto why = checkpoint.save(robot, node.last_report()); !why.empty()) spdlog::error("checkpoint: {}", why);
  link_.wait_for_acks(2000 * kMs);
  if (radio) spdlog::info("radio: {}", radio->summary());
  if (!ended) {
    *env_.err << "robot_node: no frame for " << def_.idle_s << " s: the world is gone (checkpoint "
              << checkpoint.path() << " saved)\n";
  }
  const int status = exit_status(node, !ended, def_.ticks);
  const std::string done = final_line(node, checkpoint.published(), link_.dropped_summary(),
                                      radio ? std::optional<uint64_t>(radio->dropped()) : std::nullopt, status);
  spdlog::info("{}", done);
  *env_.err << done << "\n";
  return status;
}

}  // namespace swarm::robot
