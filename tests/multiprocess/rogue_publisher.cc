// rogue_publisher: a hostile participant for the multi-process tests
// (issue 17). It joins a live swarm's domains as anyone can without DDS
// Security and writes forged samples of one class, through the swarm's own
// topics and QoS (dds/dds_bus.h, dds/dds_radio.h):
//   frame TICK        a frame of that tick, with a slot for every robot
//   finished TICK     a final status of that tick (swarm_status and
//                     swarm_control), as the world sends at the run's end
//   report TICK       a report of robot --robot at that tick, honest in form
//   fitness           a report at the swarm's current tick + 1 with fitness
//                     1e300 (not 100 plants / tau)
//   motor             motors of robot --robot for the swarm's current tick,
//                     from this process (not the one that joined as it)
//   join              joins asking for robot --robot (not ready), each with a
//                     nonce of its own, as a stranger locking it out would
//                     (once the world's and the monitor's readers know us)
//   genome            gossip to every robot: a fresh item of robot --robot
//                     whose genome has fitness 999,999 (under newscast's
//                     old limit of 1e6)
// A TICK of the form +K is K ticks after the swarm's current tick (read
// from its statuses first). Exit 0 once the samples were written and
// acknowledged (bounded), 1 on a DDS failure, 2 on bad arguments.
#include <chrono>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <thread>

#include "dds/dds_bus.h"
#include "dds/dds_radio.h"
#include "util/flags.h"
#include "util/text.h"

namespace {

using swarm::dds::DdsBus;
using Clock = std::chrono::steady_clock;

constexpr const char* kUsage = R"(usage: rogue_publisher --domain D --robots N WHAT [TICK]
WHAT: frame TICK | finished TICK | report TICK | fitness | motor | join | genome
TICK: a tick, or +K: K ticks after the swarm's current one
Options: --robot R (default 0) --count C (default 3)
  --secure DIR --identity NAME  join with NAME's certificate from DIR
                    (launch/make_security.sh; another CA's, to be refused)
  --as K            write motors and reports in robot K's partition (a
                    stolen robot-K certificate's); default the free ids'
  --wait S          how long to wait for the swarm's readers (default 20)
  --every-ms M      M ms between samples (default 0: at once): a rogue that
                    keeps at it is not foiled by one sample lost in discovery
Exit 1 also when no reader of the swarm matched within --wait.
)";

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The swarm's current tick, from the world's statuses (a monitor's view),
// read again right before each forged sample that must be "now".
class SwarmClock {
 public:
  SwarmClock(uint32_t domain, uint32_t robots, const swarm::dds::NetworkDef& net)
      : bus_(swarm::Role::kMonitor, {domain, net, robots, false, "role=rogue"}) {
    bus_.add(static_cast<swarm::StatusHandler*>(&last_));
  }
  std::optional<uint64_t> now() {
    const auto t0 = Clock::now();
    bus_.poll(DDS_MSECS(20));  // the latest
    while (!last_.tick && since(t0) < 20) bus_.poll(DDS_MSECS(100));
    return last_.tick;
  }

 private:
  struct Last : swarm::StatusHandler {
    std::optional<uint64_t> tick;
    // Not our own forged final statuses, which this reader hears too.
    void on_status(const swarm::WorldStatus& s) override {
      if (!s.finished) tick = s.tick;
    }
  } last_;
  DdsBus bus_;
};

// Waits (bounded) until `matched` readers know us: forged samples written
// before discovery would be lost, and the test would prove nothing.
double g_wait_s = 20;

template <typename F>
bool await(F matched) {
  const auto t0 = Clock::now();
  while (!matched()) {
    if (since(t0) > g_wait_s) {
      std::cerr << "rogue_publisher: no reader of the swarm matched us within " << g_wait_s << " s\n";
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // polling discovery, bounded
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  swarm::util::Flags flags({"domain", "robots", "robot", "count", "secure", "identity", "wait", "every-ms", "as"}, {});
  if (auto err = flags.parse(argc, argv); !err.empty() || flags.help()) {
    std::cerr << (err.empty() ? "" : "rogue_publisher: " + err + "\n") << kUsage;
    return err.empty() ? 0 : 2;
  }
  uint64_t domain = 0, robots = 0, robot = 0, count = 3;
  const auto& pos = flags.positional();
  if (!swarm::util::parse_u64(flags.get("domain"), &domain) || !swarm::util::parse_u64(flags.get("robots"), &robots) ||
      robots == 0 || !swarm::util::parse_u64(flags.get("robot", "0"), &robot) ||
      !swarm::util::parse_u64(flags.get("count", "3"), &count) || pos.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string what = pos[0];
  swarm::dds::NetworkDef net;
  net.security = {flags.get("secure"), flags.get("identity")};
  if (auto why = swarm::dds::check_security(net.security); !why.empty()) {
    std::cerr << "rogue_publisher: " << why << "\n";
    return 2;
  }
  uint64_t wait_s = 20;
  if (flags.has("wait") && !swarm::util::parse_u64(flags.get("wait"), &wait_s)) return 2;
  g_wait_s = static_cast<double>(wait_s);
  uint64_t as = swarm::kAnyRobotId;
  if (flags.has("as") && !swarm::util::parse_u64(flags.get("as"), &as)) return 2;
  uint64_t every_ms = 0;
  if (flags.has("every-ms") && !swarm::util::parse_u64(flags.get("every-ms"), &every_ms)) return 2;
  const auto pace = [every_ms] {
    if (every_ms) std::this_thread::sleep_for(std::chrono::milliseconds(every_ms));  // the rogue's pace
  };
  const auto n = static_cast<uint32_t>(robots);
  const auto speaker = static_cast<uint32_t>(as);
  const auto body = static_cast<uint32_t>(domain);
  try {
    // TICK: absolute, or +K after the swarm's tick read just before the write.
    uint64_t tick = 0, offset = 0;
    bool relative = what == "fitness" || what == "genome" || what == "motor";
    // A genome's item must be fresher than the real one the robots hold
    // (else newscast ignores it unread) and within their tolerance of 100
    // ticks ahead; a report must be later than its robot's last one.
    if (what == "genome") offset = 90;
    if (what == "fitness") offset = 30;
    if (pos.size() > 1 && pos[1][0] == '+') {
      relative = true;
      if (!swarm::util::parse_u64(pos[1].substr(1), &offset)) return 2;
    } else if (!relative && what != "join" && (pos.size() < 2 || !swarm::util::parse_u64(pos[1], &tick))) {
      std::cerr << kUsage;
      return 2;
    }
    std::optional<SwarmClock> clock;
    if (relative) clock.emplace(body, n, net);
    const auto tick_now = [&]() -> uint64_t {
      if (!relative) return tick;
      const auto t = clock->now();
      if (!t) throw std::runtime_error("no status from a world on domain " + std::to_string(domain));
      return tick = *t + offset;
    };
    if (what == "frame" || what == "finished") {
      DdsBus bus(swarm::Role::kWorld, {body, net, n, false, "role=rogue"});
      // Every robot's frame reader, and for a status the monitor's reader.
      if (!await([&] { return bus.lockstep_matched() >= n && (what == "frame" || bus.status_readers() >= 1); })) {
        return 1;
      }
      for (uint64_t i = 0; i < count; ++i) {
        if (what == "frame") {
          swarm::Frame f;
          f.tick = tick_now() + i;
          f.sensors.resize(n);
          f.plants_eaten.assign(n, 0);
          bus.publish(f);
        } else {
          swarm::WorldStatus s;
          s.tick = tick_now();
          s.robots = n;
          s.robots_present = n;
          s.finished = true;
          bus.publish(s);
        }
        pace();
      }
      bus.wait_for_acks(DDS_SECS(10));  // bounded; every matched reader has it then
    } else if (what == "report" || what == "fitness") {
      DdsBus bus(swarm::Role::kRobot, {body, net, n, false, "role=rogue", swarm::dds::kMaxPlantsEaten, speaker});
      // The monitor's report reader must know our writer: what we write
      // before, and then leave, it never sees.
      if (!await([&] { return bus.report_readers() >= 1; })) return 1;
      for (uint64_t i = 0; i < count; ++i) {
        swarm::EvaluationReport r;
        r.robot_id = static_cast<uint32_t>(robot);
        r.tick = tick_now() + (relative ? 0 : i);
        r.tau = 64;
        r.plants = 1;
        r.fitness = what == "fitness" ? 1e300 : 100.0 / 64;
        r.genome_fitness = r.fitness;
        r.is_child = true;
        bus.publish(r);
        pace();
      }
      bus.wait_for_acks(DDS_SECS(10));  // bounded; every matched reader has it then
    } else if (what == "motor") {
      DdsBus bus(swarm::Role::kRobot, {body, net, n, false, "role=rogue", swarm::dds::kMaxPlantsEaten, speaker});
      if (!await([&] { return bus.lockstep_matched() >= 1; })) return 1;
      for (uint64_t i = 0; i < count; ++i) {
        swarm::MotorCommand m;
        m.robot_id = static_cast<uint32_t>(robot);
        m.tick = tick_now();
        m.motor = {1.0, -1.0};
        bus.publish(m);
        pace();
      }
      bus.wait_for_acks(DDS_SECS(10));  // bounded; the world has them then
    } else if (what == "join") {
      DdsBus bus(swarm::Role::kRobot, {body, net, n, false, "role=rogue", swarm::dds::kMaxPlantsEaten, speaker});
      // Both readers of joins, the world's and the monitor's: a join
      // written before the world's reader knows us never reaches it.
      if (!await([&] { return bus.join_readers() >= 2; })) return 1;
      for (uint64_t i = 0; i < count; ++i) {
        bus.publish_join(0xBAD0000 + i, static_cast<uint32_t>(robot), false);
        bus.wait_for_acks(DDS_SECS(10));  // keep-last 1: each is delivered before the next
        pace();
      }
    } else if (what == "genome") {
      swarm::dds::RadioDef def;
      def.domain = swarm::dds::radio_domain(body);
      def.identity = "role=rogue";
      def.net = net;
      for (uint32_t i = 0; i < n; ++i) def.peers.push_back(i);
      swarm::dds::DdsRadio radio(static_cast<uint32_t>(robot), def);
      if (!await([&] { return radio.ready(); })) return 1;
      swarm::GenomeRecord g;
      g.id = (robot << 40) | 0xFFFFFF;
      g.genes.assign(85, 0.0);
      for (size_t k = 42; k < 84; ++k) g.genes[k] = 0.1;  // sigmas above the floor
      g.genes[84] = 0.5;                                  // x_tau
      g.fitness = 999'999;
      g.evaluations = 1;
      for (uint64_t i = 0; i < count; ++i) {
        const uint64_t at = tick_now();
        for (uint32_t d = 0; d < n; ++d) {
          if (d == robot) continue;
          swarm::GossipMessage m;
          m.sender = static_cast<uint32_t>(robot);
          m.destination = d;
          m.exchange_id = 0xBAD0000 + i;
          m.sent_tick = at - offset;  // fresh: no other check than the fitness stops it
          m.items.push_back({static_cast<uint32_t>(robot), at, swarm::Population({g})});
          radio.send(m, at);
        }
        pace();
      }
      // The radio's own thread writes them: wait until it has.
      if (!await([&] { return radio.counters().sent >= count * (n - 1); })) return 1;
    } else {
      std::cerr << "rogue_publisher: unknown WHAT '" << what << "'\n" << kUsage;
      return 2;
    }
    std::cerr << "rogue_publisher: wrote " << count << " forged " << what << " samples (tick " << tick << ")\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "rogue_publisher: " << e.what() << "\n";
    return 1;
  }
}
