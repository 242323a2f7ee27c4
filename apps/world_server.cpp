// world_server: the world of the distributed swarm (DESIGN.md §1). Steps
// physics and sensors in lockstep: publish Frame(t), wait for every present
// robot's Motor(t) or the deadline, step. A robot that misses the deadline is
// marked absent and stands still; it rejoins by answering a later frame.
#include <chrono>
#include <cstdio>

#include "apps/process.h"
#include "util/progress_line.h"
#include "dds/dds_bus.h"
#include "core/identity.h"
#include "monitor/tick_watch.h"
#include "util/text.h"
#include "world_server/join_desk.h"
#include "world_server/lockstep.h"
#include "world_server/world.h"
#include "world_server/world_lines.h"
#include "world_server/world_node.h"

namespace {

using Clock = std::chrono::steady_clock;
using swarm::apps::since;
using swarm::dds::DdsBus;
using swarm::world::JoinDesk;

constexpr const char* kUsage = R"(usage: world_server [options]

The world server of the distributed swarm: arena, bodies, sensors, plants and
seasons, stepped in lockstep with the robot_node processes over DDS.

)";
constexpr const char* kUsageTail = R"(  --deadline-ms MS  how long a tick waits for motors before the silent robots
                    are marked absent and stand still (default 200)
  --start-timeout S seconds to wait for all robots to join before starting
                    with those present (default 120: a robot takes up
                    to its --discovery-timeout, 90 s, to learn the swarm);
                    none present then: exit 1
  --quiet           no progress line
  --help            this text
Exit status: 0 done, 1 failed, 2 bad input, 130 stopped by SIGINT/SIGTERM
(the final status still goes out: robots and the monitor end too).
)";

// A frame is sent again after this long without all answers. Much shorter
// (20 ms), a tick slowed by gossip load draws a second frame and 50
// duplicate motors, which make the next tick slower still.
constexpr int64_t kRepublishMs = 100;

struct Options {
  uint64_t deadline_ms = 200, start_timeout = 120;
};

bool parse_options(const swarm::util::Flags& flags, Options* o) {
  if (!swarm::util::parse_u64(flags.get("deadline-ms", "200"), &o->deadline_ms) || o->deadline_ms == 0 ||
      !swarm::util::parse_u64(flags.get("start-timeout", "120"), &o->start_timeout)) {
    std::cerr << "world_server: --deadline-ms and --start-timeout take whole numbers (ms >= 1)\n";
    return false;
  }
  return true;
}

// Answers joins (world_server/join_desk.h); they are read through the
// waitset, in poll().
void answer_joins(DdsBus& bus, JoinDesk& desk) {
  bus.on_join = [&bus, &desk](uint64_t nonce, uint32_t id, bool ready) {
    const auto a = desk.on_join(nonce, id, ready);
    bus.publish_join_reply(nonce, a.id, ready);
    if (a.joined) spdlog::info("robot {} joined", a.id);
    if (!a.why.empty()) {
      spdlog::warn("join refused (asked for {}): {}",
                   id == JoinDesk::kAnyId ? "any id" : std::to_string(id), a.why);
    }
  };
}

// Until every robot has joined, or the timeout (then we start with those
// present). A robot's join travels on a topic of its own: our frame writer
// and motor reader may not know it yet, and a robot the first frames miss is
// marked absent at once. So we also wait (within the same bound) for those.
void wait_for_robots(DdsBus& bus, const swarm::world::WorldNode& node, uint32_t robots,
                     const Options& o) {
  const auto t0 = Clock::now();
  const auto open = [&] {
    return !swarm::util::stop_requested() && since(t0) < static_cast<double>(o.start_timeout);
  };
  while (open() && node.present_count() < robots) bus.poll(DDS_MSECS(50));
  while (open() && bus.lockstep_matched() < node.present_count()) bus.poll(DDS_MSECS(10));
  if (!swarm::util::stop_requested()) {
    spdlog::info("starting with {} of {} robots after {:.2f}s", node.present_count(), robots,
                 since(t0));
  }
}

// The lockstep to the last tick or a stop. The motor listener advances the
// ticks (world_server/lockstep.h); this thread keeps time: deadline,
// republishing, joins, the progress line.
swarm::world::RunStats run_lockstep(DdsBus& bus, swarm::world::WorldNode& node, uint64_t ticks,
                      const Options& o, swarm::util::ProgressLine& progress) {
  const auto robots = static_cast<uint32_t>(node.world().def().robot_count);
  swarm::world::Lockstep::Def ldef;
  ldef.ticks = ticks;
  ldef.deadline_ns = static_cast<int64_t>(o.deadline_ms) * 1'000'000;
  ldef.republish_ns = kRepublishMs * 1'000'000;
  swarm::world::Lockstep step(&node, &bus, ldef, [] {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
        .count();
  });
  step.on_presence = [&](uint32_t present, uint64_t tick) {
    spdlog::info("robots present {}/{} at tick {}", present, robots, tick);
  };
  bus.add(static_cast<swarm::MotorHandler*>(&step));
  bus.set_wake_when([&] { return step.finished(); });
  // The lockstep summed over about a second, for watchers (swarm_lockstep):
  // one sample a second for them instead of a status a tick.
  swarm::monitor::TickWatch window;
  node.after_status = [&window](const swarm::WorldStatus& s) { window.on_status(s); };
  auto window_at = Clock::now();
  const auto t0 = Clock::now();
  std::unique_lock<std::mutex> lock(bus.mutex());
  step.start();
  while (!swarm::util::stop_requested() && !step.finished()) {
    const int64_t wait = step.on_timer();
    if (step.finished()) break;
    if (since(window_at) >= 1.0) {
      window_at = Clock::now();
      if (window.ticks() > 0) bus.publish(window.window());
      window.reset();
    }
    if (progress.due()) {
      progress.show(swarm::world::progress_line(node.world().tick(), ticks, since(t0), node.present_count(), robots));
    }
    lock.unlock();
    bus.poll(0);  // joins
    lock.lock();
    if (wait > 0) {
      bus.wait_until(lock, [&] { return step.finished() || swarm::util::stop_requested(); },
                     std::min<int64_t>(wait, DDS_MSECS(100)));
    }
  }
  if (window.ticks() > 0) bus.publish(window.window());
  node.after_status = nullptr;
  lock.unlock();
  bus.set_wake_when(nullptr);
  bus.remove(static_cast<swarm::MotorHandler*>(&step));
  return {since(t0), step.republished(), step.deadlines_missed()};
}

}  // namespace

int main(int argc, char** argv) {
  swarm::util::Flags flags(swarm::apps::process_flag_names({"deadline-ms", "start-timeout"}),
                     swarm::apps::process_bool_flag_names({"quiet"}));
  if (auto err = flags.parse(argc, argv); !err.empty()) {
    std::cerr << "world_server: " << err << "\n";
    return 2;
  }
  if (flags.help()) {
    std::cout << kUsage << swarm::apps::kProcessFlagsHelp << kUsageTail;
    return 0;
  }
  swarm::apps::ProcessSetup ps;
  Options o;
  if (!swarm::apps::load_process_setup(flags, "world_server", &ps) || !parse_options(flags, &o) ||
      !swarm::apps::set_security_identity("world_server", "world", &ps.net)) {
    return 2;
  }
  const auto& setup = ps.setup;
  swarm::apps::setup_logging(flags, setup.out_dir, "world_server");
  swarm::util::install_stop_handlers();
  const auto robots = static_cast<uint32_t>(setup.world.robot_count);

  try {
    swarm::world::World world(setup.world);
    DdsBus bus(swarm::dds::Role::kWorld, {swarm::dds::body_domain(ps.domain), ps.net, robots, true,
                                      swarm::format_identity(swarm::this_process("world"))});
    swarm::world::WorldNode node(&world, &bus, /*all_present=*/false);
    JoinDesk desk(&node, robots);
    answer_joins(bus, desk);
    spdlog::info("world_server: {} robots, {} ticks, domain {}, waiting for robots", robots,
                 setup.ticks, ps.domain);
    wait_for_robots(bus, node, robots, o);
    if (swarm::util::stop_requested()) {
      std::cerr << "world_server: stopped before tick 0; " << swarm::util::exit_meaning(130) << "\n";
      return 130;
    }
    // A world of none: every robot failed to start (their stderr says why).
    if (node.present_count() == 0) {
      std::cerr << "world_server: no robot joined within " << o.start_timeout << " s (--start-timeout); "
                << swarm::util::exit_meaning(1) << "\n";
      node.publish_final_status();  // the monitor and any robot still starting end too
      bus.wait_for_acks(DDS_SECS(2));
      return 1;
    }

    swarm::util::ProgressLine progress(flags.has("quiet"));
    const swarm::world::RunStats run = run_lockstep(bus, node, setup.ticks, o, progress);
    // The last status says the run is over: robots and the monitor exit.
    node.publish_final_status();
    progress.end();
    // Stopped before the run's last tick: 130, as every program.
    const int status = world.tick() < setup.ticks && swarm::util::stop_requested() ? 130 : 0;
    const std::string done = swarm::world::final_line(world.tick(), run, node.rejected_total(), node.late(),
                                                      bus.dropped_summary(), status);
    spdlog::info("{}", done);
    std::fprintf(stderr, "%s\n", done.c_str());
    // The final status must reach everyone before the writer goes: wait
    // until the readers have acknowledged it (bounded).
    bus.wait_for_acks(DDS_SECS(2));
    return status;
  } catch (const std::exception& e) {
    spdlog::error("world_server: {}", e.what());
    std::cerr << "world_server: " << e.what() << "\n";
    return 1;
  }
}
