// swarm_inspect: a DDS traffic inspector that knows the swarm (issue 15,
// docs/inspect.md). Flags -> the DDS edge (dds/dds_inspector.h, a passive
// participant; dds/dds_replayer.h for replay) -> the loops, which know no
// DDS (inspect/watch.h, inspect/replay.h).
#include <unistd.h>

#include <iostream>
#include <memory>

#include "dds/dds_inspector.h"
#include "dds/dds_replayer.h"
#include "dds/dds_topics.h"
#include "dds/network_flags.h"
#include "inspect/command.h"
#include "inspect/loop_clock.h"
#include "inspect/replay.h"
#include "inspect/usage.h"
#include "inspect/watch.h"
#include "util/stop.h"

namespace inspect = swarm::inspect;

int main(int argc, char** argv) {
  swarm::util::Flags flags({"domain", "dds-config", "secure", "run", "seconds", "robot", "field", "count", "dot", "png",
                            "topic", "rate", "wait-readers", "duty", "receivers", "gossip-groups"},
                           {"multicast", "json", "csv", "genes", "reliable"});
  if (auto err = flags.parse(argc, argv); !err.empty()) {
    std::cerr << "swarm_inspect: " << err << "\n";
    return 2;
  }
  if (flags.help()) {
    std::cout << inspect::kUsage;
    return 0;
  }
  const auto& topics = swarm::dds::swarm_topics();
  inspect::InspectOptions o;
  if (auto why = inspect::parse_inspect_options(flags, topics, &o); !why.empty()) {
    std::cerr << "swarm_inspect: " << why << "\n";
    return 2;
  }
  swarm::dds::InspectDef def;
  if (auto why = swarm::dds::load_network_flags(flags, &def.domain, &def.net); !why.empty()) {
    std::cerr << "swarm_inspect: " << why << "\n";
    return 2;
  }
  if (!swarm::dds::set_security_identity("swarm_inspect", "inspect", &def.net, std::cerr)) return 2;
  def.topics = inspect::topics_for(o, topics);
  def.keep_cdr = o.command == "record";
  def.reliable = flags.has("reliable");
  if (o.command == "gossip") def.gossip_receivers = static_cast<uint32_t>(o.receivers);
  def.gossip_groups = static_cast<uint32_t>(o.gossip_groups);
  swarm::util::install_stop_handlers();
  const std::atomic<bool>& stop = swarm::util::stop_flag();

  if (o.command == "replay") {
    const inspect::ReplayDef replay_def{o.file, def.domain, o.rate, o.wait_readers};
    const auto make_sink = [&](const std::vector<std::string>& recorded) {
      return std::make_unique<swarm::dds::DdsReplayer>(def.domain, def.net, recorded, stop);
    };
    return inspect::replay(replay_def, topics, make_sink, inspect::system_clock(), stop, std::cerr);
  }
  try {
    swarm::dds::DdsInspector source(def);
    const inspect::WatchDef watch_def{o, def.domain, def.topics, def.gossip_receivers,
                                      isatty(STDOUT_FILENO) != 0, isatty(STDERR_FILENO) != 0};
    return inspect::watch(watch_def, source, inspect::system_clock(), stop, std::cout, std::cerr);
  } catch (const std::exception& e) {
    std::cerr << "swarm_inspect: " << e.what() << "\n";
    return 1;
  }
}
