// monitor: watches the distributed swarm. Takes the robots' evaluation
// reports and the world's status, writes the same timeseries.csv,
// evaluations.csv and summary.json as the one-process run, and shows a live
// line: tick, ticks/s, robots present, swarm fitness, mean tau, gossip
// messages per second. Checkpoints each second: started again on the same
// run folder after a crash, it continues (monitor/monitor_process.h).
#include <spdlog/spdlog.h>

#include <iostream>

#include "core/identity.h"
#include "dds/dds_bus.h"
#include "dds/network_flags.h"
#include "experiment/experiment.h"
#include "experiment/process_defs.h"
#include "monitor/monitor_process.h"
#include "util/logging.h"
#include "util/stop.h"
#include "util/wall_clock.h"
#include "util/text.h"

namespace {

constexpr const char* kUsage = R"(usage: monitor [options]

The monitor of the distributed swarm: metrics and run files from the robots'
evaluation reports and the world's status, and a live status line.

)";
constexpr const char* kUsageTail = R"(  --wait-reports-ms MS  how long a tick may wait for its reports before it is
                    taken without them (a robot died with one in flight;
                    default 2000)
  --idle-timeout S  the world is gone when no status came for S seconds
                    (default 30): the files are closed with what came, and the
                    monitor exits 1
  --start-timeout S how long to wait for the world's first status (default
                    300: the world waits up to 120 s for its robots)
  --quiet           no live line
  --help            this text
It writes <run folder>/monitor_checkpoint.pb each second, after flushing its
files. Started again on a run folder that holds one (made with the same
experiment), it truncates the files to where the checkpoint was and goes on:
the robots replay their last reports to it (up to 1,000 each), so a monitor
killed and restarted within that many reports loses and repeats nothing.
Exit status: 0 the world finished, 1 failed or the world gone, 2 bad input,
130 stopped first.
)";

}  // namespace

int main(int argc, char** argv) {
  namespace dds = swarm::dds;
  namespace exp = swarm::experiment;
  swarm::util::Flags flags(swarm::util::flag_names({exp::experiment_flag_names(), dds::network_flag_names(),
                                                    {"log", "wait-reports-ms", "idle-timeout", "start-timeout"}}),
                           swarm::util::flag_names({dds::network_bool_flag_names(), {"quiet"}}));
  if (auto err = flags.parse(argc, argv); !err.empty()) {
    std::cerr << "monitor: " << err << "\n";
    return 2;
  }
  if (flags.help()) {
    std::cout << kUsage << dds::kProcessFlagsHelp << kUsageTail;
    return 0;
  }
  exp::Setup setup;
  if (const auto errors = exp::load_setup(flags.get("config"), exp::overrides_from(flags), &setup); !errors.empty()) {
    std::cerr << exp::to_string(errors);
    return 2;
  }
  const auto robots = static_cast<uint32_t>(setup.world.robot_count);
  uint32_t domain = 0;
  dds::NetworkDef net;
  std::string why = dds::load_network_flags(flags, &domain, &net);
  if (why.empty()) why = dds::check_unicast_capacity(robots, net);
  if (!why.empty()) {
    std::cerr << "monitor: " << why << "\n";
    return 2;
  }
  if (!dds::set_security_identity("monitor", "monitor", &net, std::cerr)) return 2;
  uint64_t wait_ms = 2000, idle_s = 30, start_s = 300;
  for (const std::string& why : {flags.whole_number("wait-reports-ms", 2000, 0, 3'600'000, &wait_ms, " ms"),
                                 flags.whole_number("idle-timeout", 30, 1, 1'000'000, &idle_s, " seconds"),
                                 flags.whole_number("start-timeout", 300, 1, 1'000'000, &start_s, " seconds")}) {
    if (!why.empty()) {
      std::cerr << "monitor: " << why << "\n";
      return 2;
    }
  }
  if (auto bad = swarm::util::log_to_file(flags.get("log", setup.out_dir + "/monitor.log"), "monitor"); !bad.empty()) {
    std::cerr << "monitor: " << bad << "\n";
    return 2;
  }
  swarm::util::install_stop_handlers();

  swarm::monitor::MonitorProcessDef def = exp::monitor_process_def(setup);
  def.wait_reports_s = static_cast<double>(wait_ms) / 1000.0;
  def.idle_s = static_cast<double>(idle_s);
  def.start_s = static_cast<double>(start_s);
  try {
    swarm::monitor::MonitorProcess monitor(def, exp::summarize(setup), swarm::util::stop_flag(), std::cerr);
    if (const int status = monitor.open(swarm::util::steady_s); status != 0) return status;
    dds::DdsBus bus(swarm::Role::kMonitor, {dds::body_domain(domain), net, robots, true,
                                            swarm::format_identity(swarm::this_process("monitor"))});
    swarm::util::ProgressLine progress(flags.has("quiet"));
    return monitor.run(bus, progress);
  } catch (const std::exception& e) {
    spdlog::error("monitor: {}", e.what());
    std::cerr << "monitor: " << e.what() << "\n";
    return 1;
  }
}
