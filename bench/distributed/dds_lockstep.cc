// Bare Cyclone DDS lockstep, one process per robot: the distributed swarm's
// body domain with nothing else (no radio, monitor, world physics, robot
// mind or conversion). The same wire types, QoS, built-in configuration and
// data-available listeners as dds/dds_bus.cc: the world writes one Frame
// sample per tick, every robot's listener answers with its Motor, and the
// world's Motor listener writes the next Frame once all N are in. Next to
// udp_lockstep (the same lockstep over plain UDP) it splits the swarm's cost
// into the platform's, Cyclone's, and ours. --robot bus|mind puts the swarm's
// own robot edge (DdsBus, then RobotNode and the mind) back into the robot
// processes, one piece at a time, to bisect what ours costs.
//   build/bench/distributed/dds_lockstep [--robots 50] [--ticks 20000] [--domain D]
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/run_partition.h"
#include "dds/dds_bus.h"
#include "dds/dds_config.h"
#include "dds/dds_entities.h"
#include "dds/dds_radio.h"
#include "util/flags.h"
#include "util/text.h"
#include "robot_node/robot.h"
#include "robot_node/robot_node.h"
#include "swarm_dds.h"

namespace {

using namespace swarm::dds;

constexpr const char* kUsage = R"(usage: dds_lockstep [--robots N] [--ticks T] [--domain D] [--multicast]
                    [--robot bare|bus|mind] [--gossip] [--progress] [--exec]

Lockstep over Cyclone DDS, one process per robot, as the swarm's body domain:
one Frame sample (N x 11 sensors) per tick, N keyed Motors back, reliable,
replies written inside data-available listeners. Prints ticks/s from the first
tick, after every robot has matched. Defaults: 50 robots, 20000 ticks, a
random domain in [200, 230). --multicast: the built-in config with multicast
on lo (run it in a network namespace made by launch/netns.sh).
--robot: what answers frames in each robot process (for bisecting the swarm's
cost): bare (default) a listener on a bare reader; bus the swarm's DdsBus with
a handler that answers at once; mind DdsBus, RobotNode and a Robot (default
RobotDef, no radio), as robot_node runs them. --progress: ticks/s of every
second on stderr. --exec: robots exec this program anew after the fork (a
process image of their own, as robot_node processes have; --as-robot N is
how such a robot is started).
--gossip (bare robots): the swarm's gossip traffic beside the lockstep, each
robot with our DdsRadio on domain D+1 as robot_node opens it (groups of 20):
every robot starts an exchange every 100 ticks (phases spread by id) with a
random other robot, which answers at its next frame; both messages 43 kB (21
items of 3 genomes of 85 genes, as a full newscast cache). No newscast, mind
or world: what carrying the swarm's gossip costs the bare lockstep.
)";
constexpr uint64_t kStop = UINT64_MAX;

struct Shared {
  std::mutex mu;
  std::condition_variable cv;
  uint64_t tick = 0;
  uint32_t answered = 0;
  bool done = false;
};

struct Endpoint {
  // A robot's motors go through a publisher in its speaker's partition, the
  // world reads them through a subscriber of every speaker's, as DdsBus does.
  Entity domain, participant, t_frame, t_motor, speak, speakers, writer, reader;
  Endpoint(uint32_t d, bool multicast) {
    NetworkDef net;
    net.multicast = multicast;
    domain = create_domain(d, domain_config(d, net));
    participant = create_participant(d);
    Qos topic_qos;
    topic_qos.reliable().volatile_durability();
    t_frame = create_topic(participant, &swarm_dds_Frame_desc, "swarm_frame", &topic_qos);
    t_motor = create_topic(participant, &swarm_dds_Motor_desc, "swarm_motor", &topic_qos);
  }
  void speak_as(uint32_t robot) {
    Qos q;
    q.partition(swarm::speaker_partition("", robot));
    speak = create_publisher(participant, &q);
  }
  void hear_speakers() {
    Qos q;
    q.partitions(swarm::speakers_partitions(""));
    speakers = create_subscriber(participant, &q);
  }
  void listen(const Entity& topic, const Qos& qos, dds_on_data_available_fn fn, void* arg) {
    dds_listener_t* l = dds_create_listener(arg);
    dds_lset_data_available(l, fn);
    const dds_entity_t r = dds_create_reader((speakers ? speakers : participant).get(), topic.get(), qos.get(), l);
    dds_delete_listener(l);
    reader = Entity(check(r, "dds_create_reader"));
  }
};

// --gossip: one robot's share of the swarm's newscast traffic.
struct Gossip {
  static constexpr uint64_t kPeriod = 100;  // ticks between exchanges a robot starts (RobotDef)
  std::unique_ptr<DdsRadio> radio;
  swarm::GossipMessage msg;  // a full cache; its populations shared by every send
  std::vector<swarm::GossipMessage> in;
  std::mt19937 rng;
  uint32_t robots = 0;

  Gossip(uint32_t id, uint32_t n, uint32_t domain, const NetworkDef& net) : rng(id), robots(n) {
    RadioDef rdef;
    rdef.domain = radio_domain(domain);
    rdef.net = net;
    for (uint32_t i = 0; i < n; ++i) rdef.peers.push_back(i);
    radio = std::make_unique<DdsRadio>(id, rdef);
    // As robot_node: the swarm's gossip writers discovered before the lockstep.
    radio->await_ready(60.0, [] {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));  // polling discovery, bounded
      return true;
    });
    msg.sender = id;
    std::vector<swarm::GenomeRecord> pop(3);
    for (size_t g = 0; g < pop.size(); ++g) {
      pop[g].id = (uint64_t{id} << 40) | g;
      pop[g].genes.assign(85, 0.25);
      pop[g].fitness = 1.0;
      pop[g].evaluations = 1;
    }
    const swarm::Population population(std::move(pop));
    for (uint32_t k = 0; k < 21; ++k) msg.items.push_back({k % n, 1, population});
  }
  void send(swarm::GossipKind kind, uint32_t dest, uint64_t exchange, uint64_t tick) {
    swarm::GossipMessage m = msg;  // copies pointers, not genomes
    m.kind = kind;
    m.destination = dest;
    m.exchange_id = exchange;
    m.sent_tick = tick;
    radio->send(std::move(m), tick);
  }
  // On robot `id`'s frame of `tick`: answer what came, start our exchange.
  void on_tick(uint32_t id, uint64_t tick) {
    in.clear();
    radio->receive(id, tick, in);
    for (const auto& m : in) {
      if (m.kind == swarm::GossipKind::kRequest) send(swarm::GossipKind::kReply, m.sender, m.exchange_id, tick);
    }
    if (robots > 1 && tick % kPeriod == (id * 2) % kPeriod) {
      uint32_t peer = static_cast<uint32_t>(rng() % (robots - 1));
      if (peer >= id) ++peer;
      send(swarm::GossipKind::kRequest, peer, tick, tick);
    }
  }
};

struct RobotCtx {
  uint32_t id;
  Endpoint* ep;
  Shared* sh;
  Gossip* gossip;  // nullptr without --gossip
};

// Listeners are C callbacks: nothing may be thrown through Cyclone.
void on_frame(dds_entity_t reader, void* arg) noexcept try {
  auto* c = static_cast<RobotCtx*>(arg);
  take_all<swarm_dds_Frame>(reader, [&](const swarm_dds_Frame& f, const dds_sample_info_t&) {
    if (f.tick == kStop) {
      std::lock_guard<std::mutex> lock(c->sh->mu);
      c->sh->done = true;
      c->sh->cv.notify_all();
      return;
    }
    if (c->gossip) c->gossip->on_tick(c->id, f.tick);
    const float* s = f.sensors._buffer + c->id * swarm::kSensorCount;
    swarm_dds_Motor m{c->id, f.tick, s[0] * 0.5f, s[1] * 0.5f, false};
    dds_write(c->ep->writer.get(), &m);
  });
} catch (const std::exception& e) {
  std::fprintf(stderr, "dds_lockstep: listener: %s\n", e.what());
}

enum class RobotSide { kBare, kBus, kMind };

// --robot bus: the swarm's DdsBus, answering each frame at once.
struct Answer : swarm::FrameHandler {
  DdsBus* bus;
  uint32_t id;
  void on_frame(const swarm::Frame& f) override {
    const swarm::Sensors& s = f.sensors[id];
    bus->publish(swarm::MotorCommand{id, f.tick, {s[0] * 0.5f, s[1] * 0.5f}, false});
  }
};

// --robot bus|mind: a robot process as robot_node's, without the radio.
int robot_on_bus(uint32_t id, uint32_t robots, uint32_t domain, bool multicast, bool mind) {
  NetworkDef net;
  net.multicast = multicast;
  DdsBus bus(swarm::Role::kRobot, {domain, net, robots});
  bus.set_frame_slot(id);
  std::vector<uint32_t> peers;
  swarm::robot::Robot robot(id, swarm::robot::RobotDef{}, 1, nullptr, peers);
  swarm::robot::RobotNode node(&robot, &bus);
  Answer answer;
  answer.bus = &bus;
  answer.id = id;
  // The stop frame ends us; it must not reach the robot's mind.
  struct StopOr : swarm::FrameHandler {
    swarm::FrameHandler* inner;
    bool done = false;
    void on_frame(const swarm::Frame& f) override {
      if (f.tick == kStop) {
        done = true;
      } else {
        inner->on_frame(f);
      }
    }
  } handler;
  handler.inner = mind ? static_cast<swarm::FrameHandler*>(&node) : &answer;
  bus.add(&handler);
  // As robot_node's main thread: in poll() (a waitset), not on the bus's
  // condition variable, which every frame's dispatch notifies. Bounded at
  // 10 minutes, as a bare robot.
  for (int i = 0; i < 1200; ++i) {
    bus.poll(DDS_MSECS(500));
    std::lock_guard<std::mutex> lock(bus.mutex());
    if (handler.done) return 0;
  }
  return 1;
}

[[noreturn]] void robot(uint32_t id, uint32_t robots, uint32_t domain, bool multicast, RobotSide side,
                        bool gossip) {
  try {
    if (side != RobotSide::kBare) _exit(robot_on_bus(id, robots, domain, multicast, side == RobotSide::kMind));
    Endpoint ep(domain, multicast);
    Shared sh;
    std::unique_ptr<Gossip> g;
    if (gossip) {
      NetworkDef net;
      net.multicast = multicast;
      g = std::make_unique<Gossip>(id, robots, domain, net);
    }
    RobotCtx ctx{id, &ep, &sh, g.get()};
    const BodyQos qos;
    ep.speak_as(id);
    ep.writer = create_writer(ep.speak, ep.t_motor, qos.motor);
    ep.listen(ep.t_frame, qos.frame, on_frame, &ctx);
    std::unique_lock<std::mutex> lock(sh.mu);
    // The world's stop frame ends us (and its death: PR_SET_PDEATHSIG).
    const bool stopped = sh.cv.wait_for(lock, std::chrono::minutes(10), [&] { return sh.done; });
    lock.unlock();
    ep.reader.reset();  // no listener may fire into a dying context
    if (g) std::fprintf(stderr, "dds_lockstep robot %u: %s\n", id, to_string(g->radio->counters()).c_str());
    _exit(stopped ? 0 : 1);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_lockstep robot %u: %s\n", id, e.what());
    _exit(1);
  }
}

struct WorldCtx {
  Endpoint* ep;
  Shared* sh;
  swarm_dds_Frame frame;
  uint64_t ticks;
  std::vector<uint64_t> last_tick;  // per robot: the tick of its last Motor
};

void publish(WorldCtx* w, uint64_t tick) {
  w->frame.tick = tick;
  dds_write(w->ep->writer.get(), &w->frame);
}

void on_motor(dds_entity_t reader, void* arg) noexcept try {
  auto* w = static_cast<WorldCtx*>(arg);
  std::lock_guard<std::mutex> lock(w->sh->mu);
  take_all<swarm_dds_Motor>(reader, [&](const swarm_dds_Motor& m, const dds_sample_info_t&) {
    if (m.robot_id >= w->last_tick.size() || m.tick != w->sh->tick || w->last_tick[m.robot_id] == m.tick) return;
    w->last_tick[m.robot_id] = m.tick;
    if (++w->sh->answered < w->last_tick.size()) return;
    w->sh->answered = 0;
    if (++w->sh->tick == w->ticks) {
      w->sh->done = true;
      w->sh->cv.notify_all();
      return;
    }
    publish(w, w->sh->tick);
  });
} catch (const std::exception& e) {
  std::fprintf(stderr, "dds_lockstep: listener: %s\n", e.what());
}

uint32_t matched(const Endpoint& ep) {
  dds_publication_matched_status_t pub{};
  dds_subscription_matched_status_t sub{};
  dds_get_publication_matched_status(ep.writer.get(), &pub);
  dds_get_subscription_matched_status(ep.reader.get(), &sub);
  return std::min(pub.current_count, sub.current_count);
}

}  // namespace

int main(int argc, char** argv) {
  swarm::util::Flags flags({"robots", "ticks", "domain", "robot", "as-robot"}, {"multicast", "progress", "exec", "gossip"});
  if (auto why = flags.parse(argc, argv); !why.empty()) {
    std::fprintf(stderr, "dds_lockstep: %s\n%s", why.c_str(), kUsage);
    return 2;
  }
  if (flags.help()) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  uint64_t robots = 0, ticks = 0, domain = 0;
  const std::string random_domain = std::to_string(200 + std::random_device{}() % 30);
  if (!swarm::util::parse_u64(flags.get("robots", "50"), &robots) || robots < 1 || robots > 100 ||
      !swarm::util::parse_u64(flags.get("ticks", "20000"), &ticks) || ticks < 2 ||
      !swarm::util::parse_u64(flags.get("domain", random_domain), &domain) || domain > 229) {
    std::fprintf(stderr, "dds_lockstep: --robots in [1, 100], --ticks >= 2, --domain in [0, 229]\n");
    return 2;
  }
  const bool multicast = flags.has("multicast");
  const bool progress = flags.has("progress");
  const bool exec = flags.has("exec");
  const bool gossip = flags.has("gossip");
  const std::string side_name = flags.get("robot", "bare");
  RobotSide side = RobotSide::kBare;
  if (side_name == "bus") {
    side = RobotSide::kBus;
  } else if (side_name == "mind") {
    side = RobotSide::kMind;
  } else if (side_name != "bare") {
    std::fprintf(stderr, "dds_lockstep: --robot is bare, bus or mind, got '%s'\n", side_name.c_str());
    return 2;
  }
  if (gossip && side != RobotSide::kBare) {
    std::fprintf(stderr, "dds_lockstep: --gossip goes with --robot bare\n");
    return 2;
  }

  if (flags.has("as-robot")) {
    uint64_t id = 0;
    if (!swarm::util::parse_u64(flags.get("as-robot"), &id) || id >= robots) return 2;
    robot(static_cast<uint32_t>(id), static_cast<uint32_t>(robots), static_cast<uint32_t>(domain),
          multicast, side, gossip);
  }
  // Robots first: Cyclone's threads must not exist when we fork.
  std::vector<pid_t> pids;
  auto kill_all = [&] {
    for (pid_t p : pids) kill(p, SIGKILL);
    for (pid_t p : pids) waitpid(p, nullptr, 0);
  };
  for (uint32_t i = 0; i < robots; ++i) {
    const pid_t pid = fork();
    if (pid == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (exec) {
        // A process of its own image, as robot_node is (not a fork's copy).
        const std::string id = std::to_string(i), n = std::to_string(robots),
                          d = std::to_string(domain);
        std::vector<const char*> args = {argv[0], "--as-robot", id.c_str(), "--robots", n.c_str(),
                                         "--domain", d.c_str(), "--robot", side_name.c_str()};
        if (multicast) args.push_back("--multicast");
        if (gossip) args.push_back("--gossip");
        args.push_back(nullptr);
        execv("/proc/self/exe", const_cast<char* const*>(args.data()));
        _exit(127);
      }
      robot(i, static_cast<uint32_t>(robots), static_cast<uint32_t>(domain), multicast, side, gossip);
    }
    if (pid < 0) {
      std::perror("dds_lockstep: fork");
      kill_all();
      return 1;
    }
    pids.push_back(pid);
  }

  int rc = 0;
  try {
    Endpoint ep(static_cast<uint32_t>(domain), multicast);
    Shared sh;
    WorldCtx w{&ep, &sh, {}, ticks, std::vector<uint64_t>(robots, kStop)};
    std::vector<float> sensors(robots * swarm::kSensorCount, 0.25f);
    std::vector<int32_t> eaten(robots, 0);
    w.frame.robots = static_cast<uint32_t>(robots);
    w.frame.season = 1;
    w.frame.sensors = {static_cast<uint32_t>(sensors.size()), static_cast<uint32_t>(sensors.size()),
                       sensors.data(), false};
    w.frame.plants_eaten = {static_cast<uint32_t>(robots), static_cast<uint32_t>(robots), eaten.data(), false};
    const BodyQos qos;
    ep.writer = create_writer(ep.participant, ep.t_frame, qos.frame);
    ep.hear_speakers();
    ep.listen(ep.t_motor, qos.motor, on_motor, &w);

    const auto t_start = std::chrono::steady_clock::now();
    auto since = [](std::chrono::steady_clock::time_point t) {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    };
    while (matched(ep) < robots) {
      if (since(t_start) > 120) throw std::runtime_error("robots did not match within 120 s");
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    const double start_s = since(t_start);
    const auto t0 = std::chrono::steady_clock::now();
    std::unique_lock<std::mutex> lock(sh.mu);
    publish(&w, 0);
    uint64_t seen = 0, republished = 0, tick_last = 0;
    auto t_last = t0;
    // A robot whose reader matched a moment after the writer's first write
    // misses tick 0; the same frame again is harmless (robots answer once).
    while (!sh.cv.wait_for(lock, std::chrono::milliseconds(200), [&] { return sh.done; })) {
      if (sh.tick == seen) {
        publish(&w, sh.tick);
        ++republished;
      }
      seen = sh.tick;
      if (progress && since(t_last) >= 1.0) {
        std::fprintf(stderr, "%.0f ", (sh.tick - tick_last) / since(t_last));
        tick_last = sh.tick;
        t_last = std::chrono::steady_clock::now();
      }
    }
    if (progress) std::fputc('\n', stderr);
    const double s = since(t0);
    lock.unlock();
    ep.reader.reset();
    std::printf("dds_lockstep: %llu robots, %llu ticks in %.2f s: %.0f ticks/s (start %.1f s, republished %llu)\n",
                static_cast<unsigned long long>(robots), static_cast<unsigned long long>(ticks), s,
                ticks / s, start_s, static_cast<unsigned long long>(republished));
    std::fflush(stdout);
    publish(&w, kStop);
    dds_wait_for_acks(ep.writer.get(), DDS_SECS(5));
    w.frame.sensors._buffer = nullptr;  // ours, not Cyclone's to free
    w.frame.plants_eaten._buffer = nullptr;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_lockstep: %s\n", e.what());
    kill_all();
    return 1;
  }
  for (pid_t p : pids) {
    int st = 0;
    if (waitpid(p, &st, 0) != p || !WIFEXITED(st) || WEXITSTATUS(st) != 0) rc = 1;
  }
  return rc;
}
