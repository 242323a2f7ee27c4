// robot_node: one robot of the distributed swarm (DESIGN.md §1), hosting its
// controller, its mu = 3 population and tau gene. Answers the world's frames
// over the body domain, gossips over the radio domain (newscast), publishes
// evaluation reports, checkpoints at every K-th evaluation end and on
// SIGTERM, and resumes from its checkpoint when started again with its id.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>

#include "checkpoint.pb.h"
#include "common/dds_bus.h"
#include "common/dds_radio.h"
#include "apps/process.h"
#include "common/file_io.h"
#include "robot_node/robot.h"
#include "robot_node/robot_node.h"
#include "robot_state.pb.h"

namespace {

using Clock = std::chrono::steady_clock;

constexpr const char* kUsage = R"(usage: robot_node [--id N] [options]

One robot of the distributed swarm. Without --id it asks the world server
for a free id (so a container orchestrator can start N identical robots).

  --id N            this robot's id, 0..robots-1
)";
constexpr const char* kUsageTail = R"(  --checkpoint-every K  checkpoint at every K-th evaluation end (default 1)
                    and always on SIGTERM; <run folder>/robots/robot-<id>.pb
  --radio-loss-permille P  Cyclone drops P per mille of this robot's outgoing
                    gossip packets (Internal/Test/XmitLossiness; default 0)
  --idle-timeout S  exit if no frame came for S seconds (default 30)
  --discovery-timeout S  wait at most S seconds for the radio to learn the
                    swarm's gossip writers before saying ready (default 90)
  --help            this text
Exit status: 0 done (the world said so) or stopped, 1 failed, 2 bad input.
)";

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void to_state(const swarm::EvaluationReport& r, swarm::proto::EvaluationReportState* s) {
  s->set_robot_id(r.robot_id);
  s->set_tick(r.tick);
  s->set_tau(r.tau);
  s->set_fitness(r.fitness);
  s->set_plants(r.plants);
  s->set_is_child(r.is_child);
  s->set_genome_id(r.genome_id);
  s->set_parent_a(r.parent_a);
  s->set_parent_b(r.parent_b);
  s->set_genome_fitness(r.genome_fitness);
  s->set_genome_evaluations(r.genome_evaluations);
  s->set_cache_fill(r.cache_fill);
  s->set_gossip_sent(r.gossip_sent);
  s->set_gossip_received(r.gossip_received);
  s->set_gossip_rejected(r.gossip_rejected);
}

swarm::EvaluationReport from_state(const swarm::proto::EvaluationReportState& s) {
  swarm::EvaluationReport r;
  r.robot_id = s.robot_id();
  r.tick = s.tick();
  r.tau = s.tau();
  r.fitness = s.fitness();
  r.plants = s.plants();
  r.is_child = s.is_child();
  r.genome_id = s.genome_id();
  r.parent_a = s.parent_a();
  r.parent_b = s.parent_b();
  r.genome_fitness = s.genome_fitness();
  r.genome_evaluations = s.genome_evaluations();
  r.cache_fill = s.cache_fill();
  r.gossip_sent = s.gossip_sent();
  r.gossip_received = s.gossip_received();
  r.gossip_rejected = s.gossip_rejected();
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  swarm::Flags flags(swarm::apps::process_flag_names(
                         {"id", "checkpoint-every", "radio-loss-permille", "idle-timeout", "discovery-timeout"}),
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
  uint64_t every = 1, loss = 0, idle = 30, discovery = 90, id_flag = 0;
  if (!swarm::parse_u64(flags.get("checkpoint-every", "1"), &every) || every == 0 ||
      !swarm::parse_u64(flags.get("radio-loss-permille", "0"), &loss) || loss > 1000 ||
      !swarm::parse_u64(flags.get("idle-timeout", "30"), &idle) ||
      !swarm::parse_u64(flags.get("discovery-timeout", "90"), &discovery)) {
    std::cerr << "robot_node: --checkpoint-every >= 1, --radio-loss-permille in [0, 1000], "
                 "--idle-timeout and --discovery-timeout in seconds\n";
    return 2;
  }
  const bool have_id = flags.has("id");
  if (have_id && (!swarm::parse_u64(flags.get("id"), &id_flag) || id_flag >= robots)) {
    std::cerr << "robot_node: --id must be in [0, " << robots - 1 << "], got '" << flags.get("id")
              << "'\n";
    return 2;
  }
  swarm::install_stop_handlers();

  try {
    swarm::dds::DdsBus bus(swarm::dds::Role::kRobot,
                           {swarm::dds::body_domain(ps.domain), ps.net, robots});
    // Our id: given, or granted by the world for a random nonce. Then the
    // radio, whose discovery of the swarm's 2 x N x (N-1) gossip endpoints is
    // waited for before we say "ready": done during the run, it slowed the
    // first thousands of ticks to a crawl and made robots miss deadlines.
    std::random_device rd;
    const uint64_t nonce = (static_cast<uint64_t>(rd()) << 32) ^ rd() ^ static_cast<uint64_t>(getpid());
    uint32_t id = have_id ? static_cast<uint32_t>(id_flag) : swarm::dds::DdsBus::kAnyId;
    bool replied[2] = {false, false};  // to a plain join, to a ready one
    bus.on_join_reply = [&](uint64_t n, uint32_t got, bool ready) {
      if (n != nonce) return;
      replied[ready ? 1 : 0] = true;
      if (!have_id) id = got;
    };
    // Asks until the world answers; false if it never does (or we are stopped).
    auto join = [&](bool ready) {
      const auto t_join = Clock::now();
      auto last_join = t_join - std::chrono::seconds(1);
      while (!replied[ready ? 1 : 0] && !swarm::stop_requested()) {
        if (since(last_join) >= 0.5) {
          bus.publish_join(nonce, id, ready);
          last_join = Clock::now();
        }
        bus.poll(DDS_MSECS(50));
        if (since(t_join) > static_cast<double>(idle)) {
          std::cerr << "robot_node: no world server answered within " << idle << " s\n";
          return false;
        }
      }
      return !swarm::stop_requested();
    };
    if (!have_id && !join(false)) return swarm::stop_requested() ? 0 : 1;
    if (id == swarm::dds::DdsBus::kAnyId) {
      std::cerr << "robot_node: the world has no free robot id\n";
      return 1;
    }
    const std::string name = "robot-" + std::to_string(id);
    swarm::apps::setup_logging(flags, setup.out_dir + "/robots", name);

    std::unique_ptr<swarm::dds::DdsRadio> radio;
    if (setup.gossip) {
      swarm::dds::RadioDef rdef;
      rdef.domain = swarm::dds::radio_domain(ps.domain);
      rdef.net = ps.net;
      rdef.xmit_loss_permille = static_cast<int>(loss);
      for (uint32_t i = 0; i < robots; ++i) rdef.peers.push_back(i);
      radio = std::make_unique<swarm::dds::DdsRadio>(id, rdef);
      // Ready once our peers are matched and every robot's gossip writers
      // are known here (see DdsRadio::gossip_writers_known: discovery left
      // for the run halved its speed). Bounded: a swarm with robots missing
      // starts anyway; newscast absorbs messages to peers not matched yet.
      const uint64_t writers = static_cast<uint64_t>(robots) *
                               std::min<uint64_t>(robots - 1, rdef.max_writers);
      const auto t_disc = Clock::now();
      while (!swarm::stop_requested() && since(t_disc) < static_cast<double>(discovery) &&
             !(radio->discovered() && radio->gossip_writers_known() >= writers)) {
        bus.poll(DDS_MSECS(20));
      }
      spdlog::info("radio: {} of {} peers matched, {} of {} gossip writers known after {:.2f} s",
                   radio->matched_peers(), robots - 1, radio->gossip_writers_known(), writers,
                   since(t_disc));
      radio->stop_counting();
    }
    // Our motor writer and frame reader matched with the world's, both ways,
    // before we say ready (the world checks its side too).
    {
      const auto t_match = Clock::now();
      while (!swarm::stop_requested() && bus.lockstep_matched() < 1 && since(t_match) < static_cast<double>(idle)) {
        bus.poll(DDS_MSECS(10));
      }
    }
    if (!join(true)) return swarm::stop_requested() ? 0 : 1;
    // Newscast learns its first peers as DDS discovery would: every id.
    std::vector<uint32_t> peers;
    for (uint32_t i = 0; i < robots; ++i) {
      if (i != id) peers.push_back(i);
    }
    swarm::robot::Robot robot(id, setup.robot, setup.seed, radio.get(), peers);
    swarm::robot::RobotNode node(&robot, &bus);
    bus.set_frame_slot(id);

    // Resume from our checkpoint, if there is one.
    const std::string dir = setup.out_dir + "/robots";
    const std::string ckpt = name + ".pb";
    std::filesystem::create_directories(dir);
    uint64_t published = 0;
    {
      std::ifstream in(dir + "/" + ckpt, std::ios::binary);
      swarm::proto::RobotNodeCheckpoint cp;
      if (in && cp.ParseFromIstream(&in)) {
        if (auto why = robot.restore(cp.robot()); !why.empty()) {
          std::cerr << "robot_node: " << dir << "/" << ckpt << ": " << why << "\n";
          return 1;
        }
        published = cp.evaluations_published();
        if (cp.with_last_report()) {
          const auto last = from_state(cp.last_report());
          node.set_last_report(last);
          bus.publish(last);  // in case it never left before we died
        }
        spdlog::info("resumed from checkpoint after {} evaluations", published);
      }
    }
    // Called with the bus's mutex held (frames are handled in the listener).
    auto save = [&](const std::optional<swarm::EvaluationReport>& last) {
      swarm::proto::RobotNodeCheckpoint cp;
      robot.save(cp.mutable_robot());
      cp.set_evaluations_published(published);
      if (last) {
        cp.set_with_last_report(true);
        to_state(*last, cp.mutable_last_report());
      }
      std::string bytes;
      cp.SerializeToString(&bytes);
      if (auto why = swarm::write_file_atomically(dir, ckpt, bytes); !why.empty()) {
        spdlog::error("checkpoint: {}", why);
      }
    };
    node.before_report = [&](const swarm::EvaluationReport& r) {
      ++published;
      if (published % every == 0) save(r);
    };
    bool finished = false;
    struct Finish : swarm::StatusHandler {
      bool* flag;
      void on_status(const swarm::WorldStatus& s) override {
        if (s.finished) *flag = true;
      }
    } finish;
    finish.flag = &finished;
    bus.add(static_cast<swarm::FrameHandler*>(&node));
    bus.add(static_cast<swarm::StatusHandler*>(&finish));

    spdlog::info("robot {} running", id);
    auto last_frame = Clock::now();
    uint64_t frames = 0;
    while (!swarm::stop_requested() && !finished) {
      // Frames come through the listener; this thread only watches for the end
      // (50 robots polling at 10 Hz were 1,000 wakeups a second).
      bus.poll(DDS_MSECS(500));
      std::lock_guard<std::mutex> lock(bus.mutex());
      if (node.last_tick() != UINT64_MAX && node.last_tick() + 1 != frames) {
        frames = node.last_tick() + 1;
        last_frame = Clock::now();
      }
      if (since(last_frame) > static_cast<double>(idle)) {
        spdlog::warn("no frame for {} s: the world is gone", idle);
        break;
      }
    }
    {
      std::lock_guard<std::mutex> lock(bus.mutex());
      save(node.last_report());
    }
    bus.wait_for_acks(DDS_SECS(2));
    spdlog::info("robot {} done: {} evaluations published", id, published);
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("robot_node: {}", e.what());
    std::cerr << "robot_node: " << e.what() << "\n";
    return 1;
  }
}
