// robot_node: one robot of the distributed swarm, hosting its controller,
// its mu = 3 population and tau gene. Answers the world's frames over the
// body domain, gossips over the radio domain (newscast), publishes
// evaluation reports, checkpoints at every K-th evaluation end and on
// SIGTERM, and resumes from its checkpoint when started again with its id
// (robot_node/robot_process.h).
#include <signal.h>
#include <unistd.h>

#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>
#include <random>

#include "core/identity.h"
#include "dds/dds_bus.h"
#include "dds/dds_radio.h"
#include "dds/network_flags.h"
#include "experiment/experiment.h"
#include "experiment/process_defs.h"
#include "robot_node/robot_flags.h"
#include "robot_node/robot_process.h"
#include "util/file_io.h"
#include "util/logging.h"
#include "util/stop.h"
#include "util/text.h"

int main(int argc, char** argv) {
  namespace dds = swarm::dds;
  using swarm::robot::Joiner;
  swarm::util::Flags flags(
      swarm::util::flag_names({swarm::experiment::experiment_flag_names(), dds::network_flag_names(),
                               swarm::robot::robot_flag_names(),
                               {"log", "gossip-writers", "gossip-groups", "max-gossip-writers"}}),
      dds::network_bool_flag_names());
  if (auto err = flags.parse(argc, argv); !err.empty()) {
    std::cerr << "robot_node: " << err << "\n";
    return 2;
  }
  if (flags.help()) {
    std::cout << swarm::robot::kRobotNodeUsage << dds::kProcessFlagsHelp << swarm::robot::kRobotNodeUsageTail;
    return 0;
  }
  swarm::experiment::Setup setup;
  if (const auto errors = swarm::experiment::load_setup(flags.get("config"), swarm::experiment::overrides_from(flags), &setup);
      !errors.empty()) {
    std::cerr << swarm::experiment::to_string(errors);
    return 2;
  }
  const auto robots = static_cast<uint32_t>(setup.world.robot_count);
  uint32_t domain = 0;
  dds::NetworkDef net;
  std::string why = dds::load_network_flags(flags, &domain, &net);
  if (why.empty()) why = dds::check_unicast_capacity(robots, net);
  swarm::robot::RobotProcessDef def = swarm::experiment::robot_process_def(setup);
  uint64_t loss = 0;
  dds::RadioDef radio;
  if (why.empty()) why = swarm::robot::parse_robot_flags(flags, robots, &def, &loss);
  if (why.empty()) why = dds::parse_gossip_flags(flags, robots, setup.robot.newscast.cache_size, &radio);
  radio.limits.robots = robots;
  if (!why.empty()) {
    std::cerr << "robot_node: " << why << "\n";
    return 2;
  }
  // A secure robot presents robot-<id>'s certificate; a compose replica claims an id first.
  if (!dds::set_robot_security_identity(robots, setup.out_dir + "/robots", &def.id, &net, std::cerr)) return 2;
  // The log opens once the id is known (after the join): its folder is checked now.
  const std::string log_dir = flags.has("log") ? std::filesystem::path(flags.get("log")).parent_path().string()
                                               : setup.out_dir + "/robots";
  if (auto bad = swarm::util::check_writable_folder(log_dir.empty() ? "." : log_dir); !bad.empty()) {
    std::cerr << "robot_node: " << bad << "\n";
    return 2;
  }
  swarm::util::install_stop_handlers();

  try {
    dds::DdsBus bus(swarm::Role::kRobot, {dds::body_domain(domain), net, robots, true,
                                          swarm::format_identity(swarm::this_process("robot")),
                                          setup.world.plants.most(), def.id});
    swarm::robot::RobotProcessEnv env;
    // The radio, once it has discovered the swarm (DdsRadio::ready()): with a
    // writer per destination, discovering the 2 x N x (N-1) gossip endpoints
    // during the run slows the first thousands of ticks to a crawl and makes
    // robots miss deadlines. Bounded: a swarm with robots missing starts
    // anyway; newscast absorbs messages to peers not matched yet.
    env.open_radio = [&](uint32_t id, double discovery_s) {
      dds::RadioDef rdef = radio;
      rdef.domain = dds::radio_domain(domain);
      rdef.net = net;
      rdef.xmit_loss_permille = static_cast<int>(loss);
      rdef.identity = swarm::format_identity(swarm::this_process("robot", id));
      for (uint32_t i = 0; i < robots; ++i) rdef.peers.push_back(i);
      auto r = std::make_unique<dds::DdsRadio>(id, rdef);
      r->await_ready(discovery_s, [&bus] {
        bus.poll(20'000'000);
        return !swarm::util::stop_requested();
      });
      return std::unique_ptr<swarm::CountingRadio>(std::move(r));
    };
    env.die = [] { ::raise(SIGKILL); };
    std::random_device rd;
    env.new_nonce = [&rd] { return ((static_cast<uint64_t>(rd()) << 32) ^ rd() ^ static_cast<uint64_t>(getpid())) | 1; };
    env.on_id = [&](uint32_t id) {
      if (auto bad = swarm::util::log_to_file(
              flags.get("log", setup.out_dir + "/robots/robot-" + std::to_string(id) + ".log"), "robot-" + std::to_string(id));
          !bad.empty()) {
        std::cerr << "robot_node: " << bad << "\n";  // its folder was writable at start
      }
    };
    env.stop = &swarm::util::stop_flag();
    env.err = &std::cerr;
    return swarm::robot::RobotProcess(def, bus, std::move(env)).run();
  } catch (const std::exception& e) {
    spdlog::error("robot_node: {}", e.what());
    std::cerr << "robot_node: " << e.what() << "\n";
    return 1;
  }
}
