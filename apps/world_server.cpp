// world_server: the world of the distributed swarm. Steps physics and
// sensors in lockstep with the robot_node processes over DDS: publish
// Frame(t), wait for every present robot's Motor(t) or the deadline, step.
// A robot that misses the deadline is marked absent and stands still; it
// rejoins by answering a later frame (world_server/world_process.h).
#include <spdlog/spdlog.h>

#include <iostream>

#include "core/identity.h"
#include "dds/dds_bus.h"
#include "dds/network_flags.h"
#include "experiment/experiment.h"
#include "experiment/process_defs.h"
#include "util/logging.h"
#include "util/stop.h"
#include "util/text.h"
#include "world_server/world_process.h"

namespace {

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
  --view-hz HZ      publish the arena for watchers (swarm_view, swarm_inspect
                    echo swarm_view) HZ times a second (default 10; 0: never)
  --quiet           no progress line
  --help            this text
Exit status: 0 done, 1 failed, 2 bad input, 130 stopped by SIGINT/SIGTERM
(the final status still goes out: robots and the monitor end too).
)";

}  // namespace

int main(int argc, char** argv) {
  namespace dds = swarm::dds;
  swarm::util::Flags flags(
      swarm::util::flag_names({swarm::experiment::experiment_flag_names(), dds::network_flag_names(),
                               {"log", "deadline-ms", "start-timeout", "view-hz"}}),
      swarm::util::flag_names({dds::network_bool_flag_names(), {"quiet"}}));
  if (auto err = flags.parse(argc, argv); !err.empty()) {
    std::cerr << "world_server: " << err << "\n";
    return 2;
  }
  if (flags.help()) {
    std::cout << kUsage << dds::kProcessFlagsHelp << kUsageTail;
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
  uint64_t deadline_ms = 200, start_timeout = 120, view_hz = 10;
  for (const std::string& bad : {flags.whole_number("deadline-ms", 200, 1, 3'600'000, &deadline_ms, " ms"),
                                 flags.whole_number("start-timeout", 120, 1, 1'000'000, &start_timeout, " seconds"),
                                 flags.whole_number("view-hz", 10, 0, 1000, &view_hz, " views a second")}) {
    if (why.empty()) why = bad;
  }
  if (!why.empty()) {
    std::cerr << "world_server: " << why << "\n";
    return 2;
  }
  if (!dds::set_security_identity("world_server", "world", &net, std::cerr)) return 2;
  if (auto bad = swarm::util::log_to_file(flags.get("log", setup.out_dir + "/world_server.log"), "world_server"); !bad.empty()) {
    std::cerr << "world_server: " << bad << "\n";
    return 2;
  }
  swarm::util::install_stop_handlers();

  swarm::world::WorldProcessDef def = swarm::experiment::world_process_def(setup);
  def.deadline_ns = static_cast<int64_t>(deadline_ms) * 1'000'000;
  def.start_timeout_s = static_cast<double>(start_timeout);
  def.view_hz = static_cast<double>(view_hz);
  try {
    swarm::world::World world(setup.world);
    dds::DdsBus bus(swarm::Role::kWorld, {dds::body_domain(domain), net, robots, true,
                                          swarm::format_identity(swarm::this_process("world"))});
    spdlog::info("world_server: domain {}{}", domain, net.run.empty() ? "" : ", run " + net.run);
    swarm::util::ProgressLine progress(flags.has("quiet"));
    return swarm::world::WorldProcess(def, world, bus, swarm::util::stop_flag(), std::cerr).run(progress);
  } catch (const std::exception& e) {
    spdlog::error("world_server: {}", e.what());
    std::cerr << "world_server: " << e.what() << "\n";
    return 1;
  }
}
