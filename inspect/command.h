#pragma once
// swarm_inspect's command line (docs/inspect.md): the command, its options,
// the topics each command reads, and the text of each view. No DDS here:
// the program passes in the swarm's topic names and what discovery saw.

#include <cstdint>
#include <string>
#include <vector>

#include "util/flags.h"
#include "core/gossip.h"
#include "core/inspected.h"
#include "inspect/views.h"

namespace swarm::inspect {

struct InspectOptions {
  std::string command, topic;
  double seconds = 0;  // 0: until Ctrl-C
  bool json = false, csv = false, genes = false;
  int64_t robot = -1;
  uint64_t count = 0;
  std::vector<std::string> fields;
  std::string dot, png;
  std::string file;                 // record, replay
  std::vector<std::string> topics;  // hz, bw, record: --topic
  double rate = 1.0, wait_readers = 5.0;
  double duty = 0.1;        // hz, bw: the share of time the busy topics are read
  uint64_t receivers = 10;  // gossip: the robots whose gossip is read (0: all)
  uint64_t gossip_groups = kDefaultCacheSize;  // the swarm's addressing groups (robot_node's default)
};

// The command and its options from `flags`; `topics` are the swarm's topic
// names. "" or what is wrong, for the user.
std::string parse_inspect_options(const util::Flags& flags, const std::vector<std::string>& topics, InspectOptions* o);

// Topics of every tick, or hundreds of samples a second: hz and bw read
// them in bursts.
bool busy_topic(const std::string& topic);

// Which topics a command reads (the fewer, the lighter on the swarm).
std::vector<std::string> topics_for(const InspectOptions& o, const std::vector<std::string>& topics);

// The text of the view the command shows (ls, hz, bw, links, ticks,
// robots, gossip; "" for the others), `now` seconds into the watch.
std::string render_view(const InspectOptions& o, const Views& views, const std::vector<ParticipantInfo>& participants,
                        const std::vector<EndpointInfo>& endpoints, double now);

// replay's pace: how long to wait before writing a sample received at
// `sample_ns` when the first was received at `first_ns`, `elapsed` seconds
// into the replay, at `rate` times the recorded speed (0: no wait).
double replay_wait(int64_t first_ns, int64_t sample_ns, double rate, double elapsed);

}  // namespace swarm::inspect
