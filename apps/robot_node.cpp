// robot_node: one robot of the distributed swarm (DESIGN.md §1), hosting its
// controller, its mu = 3 population and tau gene. Answers the world's frames
// over the body domain, gossips over the radio domain (newscast), publishes
// evaluation reports, checkpoints at every K-th evaluation end and on
// SIGTERM, and resumes from its checkpoint when started again with its id.
#include <signal.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <random>

#include "apps/process.h"
#include "dds/dds_bus.h"
#include "core/identity.h"
#include "dds/dds_radio.h"
#include "core/radio_faults.h"
#include "core/crash_plan.h"
#include "robot_node/joiner.h"
#include "robot_node/robot.h"
#include "robot_node/robot_checkpoint.h"
#include "robot_node/robot_node.h"
#include "robot_node/world_watch.h"

namespace {

using Clock = std::chrono::steady_clock;
using swarm::apps::since;
using swarm::dds::DdsBus;

constexpr const char* kUsage = R"(usage: robot_node [--id N] [options]

One robot of the distributed swarm. Without --id it asks the world server
for a free id (so a container orchestrator can start N identical robots).

  --id N            this robot's id, 0..robots-1
)";
constexpr const char* kUsageTail = R"(  --checkpoint-every K  checkpoint at every K-th evaluation end (default 1)
                    and always on SIGTERM; <run folder>/robots/robot-<id>.pb
  --radio-loss-permille P  Cyclone drops P per mille of this robot's outgoing
                    gossip packets (Internal/Test/XmitLossiness; default 0)
  --idle-timeout S  exit 1 if no world answers, or no frame comes, for S
                    seconds (default 30): the world is gone. Before the
                    first frame the robot waits while the world's frame
                    writer is matched (the world waits for every robot up
                    to its --start-timeout); a killed world unmatches when
                    its DDS lease ends (60 s)
  --join-timeout S  exit 1 if no world answers our join within S seconds
                    (default: --idle-timeout; launch/swarm_launch.sh gives
                    120, the world's --start-timeout: 100 robots starting
                    at once on two cores take more than 30 s to discover
                    each other)
  --discovery-timeout S  wait at most S seconds for the radio to learn the
                    swarm's gossip endpoints before saying ready (default 90;
                    at most 5 for a robot resuming from its checkpoint: it
                    joins a running swarm, some of whose robots may be dead)
  --gossip-writers MODE  how gossip is addressed (every robot of a swarm
                    must use the same; docs/distributed.md): groups (the
                    default: a writer per group of robots, --gossip-groups
                    of them, made and discovered before the run; each
                    robot keeps what is addressed to it), all (a writer per
                    destination, likewise), cache (writers per destination
                    made on first use, at most --max-gossip-writers)
  --gossip-groups G  groups for --gossip-writers groups (default: the
                    newscast cache size)
  --max-gossip-writers K  writers kept, the least recently used goes
                    (default 64; with cache, 2 x the newscast cache size)
  --help            this text
A robot the experiment's crash entries kill (core/crash_plan.h) dies by
SIGKILL on the frame of its crash tick; started again with its id, it waits
for its restart tick and resumes from its checkpoint, or, killed for good,
exits 0.
Exit status: 0 done (the world said so, or its last tick answered), 1 failed
(no free id, or the world gone), 2 bad input (or --id held by another running
robot), 130 stopped by SIGINT/SIGTERM first. The last line on stderr gives
the samples dropped by reason and the exit status.
)";

struct Options {
  uint64_t every = 1, loss = 0, idle = 30, join = 30, discovery = 90;
  swarm::dds::RadioDef radio;  // the gossip flags' part
  uint32_t id = swarm::robot::Joiner::kAnyId;  // kAnyId: ask the world for one
};

bool parse_options(const swarm::util::Flags& flags, uint32_t robots, uint32_t cache_size, Options* o) {
  if (!swarm::util::parse_u64(flags.get("checkpoint-every", "1"), &o->every) || o->every == 0 ||
      !swarm::util::parse_u64(flags.get("radio-loss-permille", "0"), &o->loss) || o->loss > 1000 ||
      !swarm::util::parse_u64(flags.get("idle-timeout", "30"), &o->idle) ||
      !swarm::util::parse_u64(flags.get("join-timeout", flags.get("idle-timeout", "30")), &o->join) ||
      !swarm::util::parse_u64(flags.get("discovery-timeout", "90"), &o->discovery)) {
    std::cerr << "robot_node: --checkpoint-every >= 1, --radio-loss-permille in [0, 1000], "
                 "--idle-timeout, --join-timeout and --discovery-timeout in seconds\n";
    return false;
  }
  if (auto why = swarm::dds::parse_gossip_flags(flags, robots, cache_size, &o->radio); !why.empty()) {
    std::cerr << "robot_node: " << why << "\n";
    return false;
  }
  uint64_t id = 0;
  if (flags.has("id")) {
    if (!swarm::util::parse_u64(flags.get("id"), &id) || id >= robots) {
      std::cerr << "robot_node: --id must be in [0, " << robots - 1 << "], got '"
                << flags.get("id") << "'\n";
      return false;
    }
    o->id = static_cast<uint32_t>(id);
  }
  return true;
}

// Asks until the world answers the stage `ready`. False if it never does
// within `idle` seconds (said on stderr) or we are stopped.
bool join(DdsBus& bus, swarm::robot::Joiner& joiner, bool ready, uint64_t idle) {
  const auto t0 = Clock::now();
  while (!joiner.answered(ready) && !swarm::util::stop_requested()) {
    if (auto ask = joiner.due(ready, since(t0))) bus.publish_join(ask->nonce, ask->id, ask->ready);
    bus.poll(DDS_MSECS(50));
    if (since(t0) > static_cast<double>(idle)) {
      std::cerr << "robot_node: no world server answered within " << idle << " s\n";
      return false;
    }
  }
  return !swarm::util::stop_requested();
}

// The radio, once it has discovered the swarm (DdsRadio::ready()): with a
// writer per destination, discovering the 2 x N x (N-1) gossip endpoints
// during the run slows the first thousands of ticks to a crawl and makes
// robots miss deadlines. Bounded: a swarm with robots missing starts anyway;
// newscast absorbs messages to peers not matched yet.
std::unique_ptr<swarm::dds::DdsRadio> open_radio(DdsBus& bus, const swarm::apps::ProcessSetup& ps,
                                                 uint32_t id, const Options& o, double discovery_s) {
  swarm::dds::RadioDef rdef = o.radio;
  rdef.domain = swarm::dds::radio_domain(ps.domain);
  rdef.net = ps.net;
  rdef.xmit_loss_permille = static_cast<int>(o.loss);
  rdef.identity = swarm::format_identity(swarm::this_process("robot", id));
  for (int i = 0; i < ps.setup.world.robot_count; ++i) rdef.peers.push_back(static_cast<uint32_t>(i));
  auto radio = std::make_unique<swarm::dds::DdsRadio>(id, rdef);
  radio->await_ready(discovery_s, [&bus] {
    bus.poll(DDS_MSECS(20));
    return !swarm::util::stop_requested();
  });
  return radio;
}

// Our motor writer and frame reader matched with the world's, both ways
// (the world checks its side too): a frame written before then is lost.
void wait_lockstep_matched(DdsBus& bus, uint64_t idle) {
  const auto t0 = Clock::now();
  while (!swarm::util::stop_requested() && bus.lockstep_matched() < 1 &&
         since(t0) < static_cast<double>(idle)) {
    bus.poll(DDS_MSECS(10));
  }
}

// The experiment's crashes over DDS (core/crash_plan.h): a robot the plan
// kills at tick T dies by SIGKILL on the frame of T, a real kill -9 (what
// it has is its checkpoint of its last evaluation end). Started again by
// its supervisor (launch/swarm_launch.sh restarts robots killed so), it
// waits while the plan has it dead, by the ticks of the world's frames
// (which reach every robot's reader, present or not).
// The ticks of the world's frames as they come (on Cyclone's thread): the
// first, the latest, and how many frames.
struct FrameTicks : swarm::FrameHandler {
  std::atomic<uint64_t> first{UINT64_MAX}, last{0}, seen{0};
  void on_frame(const swarm::Frame& f) override {
    uint64_t none = UINT64_MAX;
    first.compare_exchange_strong(none, f.tick);
    if (f.tick > last) last = f.tick;
    ++seen;
  }
};

enum class Rejoin { kNow, kNever, kWorldGone, kStopped };
Rejoin await_restart(DdsBus& bus, const std::vector<swarm::CrashEvent>& plan, uint32_t id,
                     uint64_t idle) {
  FrameTicks ticks;
  bus.add(static_cast<swarm::FrameHandler*>(&ticks));
  const DdsBus::HandlersGuard guard{bus};
  bool said = false;
  uint64_t seen = 0;
  auto heard = Clock::now();
  while (!swarm::util::stop_requested()) {
    bus.poll(DDS_MSECS(50));
    if (ticks.seen != seen) {
      seen = ticks.seen;
      heard = Clock::now();
      const auto* e = swarm::crash_at(plan, id, ticks.last);
      if (e == nullptr) return Rejoin::kNow;
      if (e->restart_tick == 0) return Rejoin::kNever;
      if (!said) spdlog::info("killed by the experiment at tick {}: back at tick {}", e->at_tick, e->restart_tick);
      said = true;
    } else if (since(heard) > static_cast<double>(idle)) {
      return Rejoin::kWorldGone;
    }
  }
  return Rejoin::kStopped;
}

// Waits until the world's frames have moved on by a tick from the first one
// seen. False if no frame came for `idle` s (the world is gone) or a stop
// was asked for.
bool await_next_tick(DdsBus& bus, uint64_t idle) {
  FrameTicks ticks;
  bus.add(static_cast<swarm::FrameHandler*>(&ticks));
  const DdsBus::HandlersGuard guard{bus};
  const auto t0 = Clock::now();
  while (!swarm::util::stop_requested() && since(t0) <= static_cast<double>(idle)) {
    bus.poll(DDS_MSECS(20));
    if (ticks.first != UINT64_MAX && ticks.last > ticks.first) return true;
  }
  return false;
}

// In front of the node: the frame of a tick the plan has us dead at is our
// last.
struct CrashGate : swarm::FrameHandler {
  swarm::FrameHandler* node = nullptr;
  const std::vector<swarm::CrashEvent>* plan = nullptr;
  uint32_t id = 0;
  void on_frame(const swarm::Frame& f) override {
    if (swarm::down_at(*plan, id, f.tick)) {
      spdlog::warn("killed by the experiment at tick {} (SIGKILL)", f.tick);
      spdlog::default_logger()->flush();
      ::raise(SIGKILL);
    }
    node->on_frame(f);
  }
};

// Frames come through the listener; this thread only watches for the end
// (50 robots polling at 10 Hz would be 1,000 wakeups a second), by the
// rules of robot_node/world_watch.h. False if the world is gone.
bool run_until_finished(DdsBus& bus, const swarm::robot::RobotNode& node, uint64_t ticks, uint64_t idle,
                        const std::function<void()>& each_second) {
  using V = swarm::robot::WorldWatch::Verdict;
  const auto t0 = Clock::now();
  double stats_at = -1.0;
  swarm::robot::WorldWatch world(ticks, static_cast<double>(idle), 0.0);
  while (!swarm::util::stop_requested() && !node.finished()) {
    bus.poll(DDS_MSECS(500));
    std::lock_guard<std::mutex> lock(bus.mutex());
    const uint64_t frames = node.last_tick() == UINT64_MAX ? 0 : node.last_tick() + 1;
    if (since(t0) - stats_at >= 1.0) {
      stats_at = since(t0);
      each_second();
    }
    switch (world.observe(frames, bus.lockstep_matched() > 0, since(t0))) {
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

int main(int argc, char** argv) {
  swarm::util::Flags flags(swarm::apps::process_flag_names(
                         {"id", "checkpoint-every", "radio-loss-permille", "idle-timeout", "join-timeout", "discovery-timeout",
                          "gossip-writers", "gossip-groups", "max-gossip-writers"}),
                     swarm::apps::process_bool_flag_names({}));
  if (auto err = flags.parse(argc, argv); !err.empty()) {
    std::cerr << "robot_node: " << err << "\n";
    return 2;
  }
  if (flags.help()) {
    std::cout << kUsage << swarm::apps::kProcessFlagsHelp << kUsageTail;
    return 0;
  }
  swarm::apps::ProcessSetup ps;
  if (!swarm::apps::load_process_setup(flags, "robot_node", &ps)) return 2;
  const auto& setup = ps.setup;
  const auto robots = static_cast<uint32_t>(setup.world.robot_count);
  Options o;
  if (!parse_options(flags, robots, setup.robot.newscast.cache_size, &o)) return 2;
  // A secure robot presents robot-<id>'s certificate, or without --id the
  // robots' shared one (launch/make_security.sh).
  const std::string identity =
      o.id == swarm::robot::Joiner::kAnyId ? std::string("robot") : "robot-" + std::to_string(o.id);
  if (!swarm::apps::set_security_identity("robot_node", identity, &ps.net)) return 2;
  swarm::util::install_stop_handlers();

  try {
    DdsBus bus(swarm::dds::Role::kRobot, {swarm::dds::body_domain(ps.domain), ps.net, robots, true,
                                      swarm::format_identity(swarm::this_process("robot"))});
    // Claim our id (given, or granted for a random nonce), then discover the
    // swarm, then say ready.
    std::random_device rd;
    const auto new_nonce = [&rd] {
      return ((static_cast<uint64_t>(rd()) << 32) ^ rd() ^ static_cast<uint64_t>(getpid())) | 1;
    };
    swarm::robot::Joiner joiner(new_nonce(), o.id);
    bus.on_join_reply = [&](uint64_t n, uint32_t id, bool ready) { joiner.on_reply(n, id, ready); };
    if (!join(bus, joiner, false, o.join)) return swarm::util::stop_requested() ? 130 : 1;
    // Restarted right after a kill -9 (its checkpoint is there), a robot can
    // ask for its id while the world still counts the killed process present:
    // until the deadline of the tick it died on marks it absent. Refused so,
    // it asks again once the world has moved on a tick (past that deadline),
    // with a fresh nonce (the world keeps its first answer to a nonce), a few
    // times: an id still refused then is held by a live process.
    const bool has_checkpoint =
        o.id != swarm::robot::Joiner::kAnyId &&
        std::filesystem::exists(swarm::robot::RobotCheckpoint(setup.out_dir + "/robots", o.id, o.every).path());
    for (int again = 0; again < 3 && joiner.refused() && has_checkpoint; ++again) {
      if (!await_next_tick(bus, o.idle)) return swarm::util::stop_requested() ? 130 : 1;
      joiner = swarm::robot::Joiner(new_nonce(), o.id);
      if (!join(bus, joiner, false, o.join)) return swarm::util::stop_requested() ? 130 : 1;
    }
    if (joiner.refused()) {
      std::cerr << "robot_node: " << joiner.why_refused() << "\n";
      return o.id == swarm::robot::Joiner::kAnyId ? 1 : 2;  // none free; bad --id
    }
    const uint32_t id = joiner.id();
    swarm::apps::setup_logging(flags, setup.out_dir + "/robots", "robot-" + std::to_string(id));
    swarm::robot::RobotCheckpoint checkpoint(setup.out_dir + "/robots", id, o.every);
    std::vector<swarm::CrashEvent> crashes;
    swarm::plan_crashes(setup.crashes, robots, setup.seed, &crashes);  // make_setup checked it
    const bool restarting = std::filesystem::exists(checkpoint.path());
    if (!crashes.empty() && restarting) {
      switch (await_restart(bus, crashes, id, o.idle)) {
        case Rejoin::kNow:
          break;
        case Rejoin::kNever:
          std::cerr << "robot_node: robot " << id << " was killed for good by the experiment; "
                    << swarm::util::exit_meaning(0) << "\n";
          return 0;
        case Rejoin::kWorldGone:
          std::cerr << "robot_node: no frame from the world for " << o.idle << " s: the world is gone\n";
          return 1;
        case Rejoin::kStopped:
          return 130;
      }
    }
    std::unique_ptr<swarm::dds::DdsRadio> radio;
    // Restarted into a running swarm, a robot does not wait for its peers:
    // some may be dead (their writers never come), every second waited it is
    // absent while the world goes on, and newscast takes the gossip lost
    // while discovery completes as it takes any loss. (A wait of at most 5 s
    // outlasted a whole 40,000-tick test run of 6 robots on a fast machine.)
    const double discovery = restarting ? 0.0 : static_cast<double>(o.discovery);
    if (setup.gossip) radio = open_radio(bus, ps, id, o, discovery);
    wait_lockstep_matched(bus, o.idle);
    if (!join(bus, joiner, true, o.join)) return swarm::util::stop_requested() ? 130 : 1;
    if (joiner.refused()) {
      std::cerr << "robot_node: " << joiner.why_refused() << "\n";
      return o.id == swarm::robot::Joiner::kAnyId ? 1 : 2;  // none free; bad --id
    }

    // Newscast learns its first peers as DDS discovery would: every id.
    std::vector<uint32_t> peers;
    for (uint32_t i = 0; i < robots; ++i) {
      if (i != id) peers.push_back(i);
    }
    // The experiment's radio faults (partitions, bursts, delay, ...) wrap
    // the DDS radio as they wrap the in-memory one (docs/robustness.md); a
    // restarted robot draws and counts its faults afresh.
    std::unique_ptr<swarm::FaultyRadio> faulty;
    swarm::Radio* robot_radio = radio.get();
    if (radio && setup.faults.any()) {
      faulty = std::make_unique<swarm::FaultyRadio>(*radio, setup.faults,
                                                    setup.seed ^ (0x9e3779b97f4a7c15ull * (id + 1ull)));
      robot_radio = faulty.get();
    }
    swarm::robot::Robot robot(id, setup.robot, setup.seed, robot_radio, peers);
    swarm::robot::RobotNode node(&robot, &bus);
    node.set_run_ticks(setup.ticks);
    bus.set_frame_slot(id);
    bool resumed = false;
    if (auto why = checkpoint.resume(&robot, &node, &resumed); !why.empty()) {
      std::cerr << "robot_node: " << why << "\n";
      return 1;
    }
    if (resumed) {
      if (node.last_report()) bus.publish(*node.last_report());  // it may never have left
      spdlog::info("resumed from checkpoint after {} evaluations", checkpoint.published());
    }
    // Called with the bus's mutex held (frames are handled in the listener).
    node.before_report = [&](const swarm::EvaluationReport& r) {
      if (auto why = checkpoint.on_report(robot, r); !why.empty()) spdlog::error("checkpoint: {}", why);
    };
    const auto t0 = Clock::now();
    node.bound_ticks([t0] { return since(t0); });
    CrashGate gate;
    gate.node = &node;
    gate.plan = &crashes;
    gate.id = id;
    bus.add(crashes.empty() ? static_cast<swarm::FrameHandler*>(&node) : &gate);
    bus.add(static_cast<swarm::StatusHandler*>(&node));
    // Declared after the handlers, so destroyed before them, on every way
    // out: a frame dispatched on Cyclone's thread into a node already
    // destroyed would write into freed memory.
    const DdsBus::HandlersGuard guard{bus};

    spdlog::info("robot {} running", id);
    // Our counters for the monitor's live line and swarm_inspect.
    const auto publish_stats = [&] {
      swarm::RobotStats s = node.stats(checkpoint.published());
      if (radio) {
        s.links = radio->links();
        const auto c = radio->counters();
        s.radio_dropped = c.dropped();
      }
      if (faulty) s.faults = faulty->counters();
      try {
        bus.publish(s);
      } catch (const swarm::dds::DdsError& e) {
        spdlog::warn("robot stats not published: {}", e.what());
      }
    };
    const bool ended = run_until_finished(bus, node, setup.ticks, o.idle, publish_stats);
    {
      std::lock_guard<std::mutex> lock(bus.mutex());
      publish_stats();  // the final counts
    }
    {
      std::lock_guard<std::mutex> lock(bus.mutex());
      if (auto why = checkpoint.save(robot, node.last_report()); !why.empty()) {
        spdlog::error("checkpoint: {}", why);
      }
    }
    bus.wait_for_acks(DDS_SECS(2));
    if (radio) spdlog::info("radio: {}", swarm::dds::to_string(radio->counters()));
    if (!ended) {
      std::cerr << "robot_node: no frame for " << o.idle << " s: the world is gone (checkpoint "
                << checkpoint.path() << " saved)\n";
    }
    const int status = swarm::robot::exit_status(node, !ended, setup.ticks);
    const std::string done =
        swarm::robot::final_line(node, checkpoint.published(), bus.dropped_summary(),
                                 radio ? std::optional<uint64_t>(radio->counters().dropped()) : std::nullopt, status);
    spdlog::info("{}", done);
    std::cerr << done << "\n";
    return status;
  } catch (const std::exception& e) {
    spdlog::error("robot_node: {}", e.what());
    std::cerr << "robot_node: " << e.what() << "\n";
    return 1;
  }
}
