#include "inspect/command.h"

#include <algorithm>
#include <set>
#include <sstream>

#include "util/text.h"
#include "inspect/print.h"

namespace swarm::inspect {
namespace {

// A number from a flag; -1 if it is none (refused by every range below).
double number_flag(const util::Flags& flags, const std::string& name) {
  try {
    return std::stod(flags.get(name));
  } catch (const std::exception&) {
    return -1;
  }
}

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string part;
  while (std::getline(ss, part, ',')) {
    if (!part.empty()) out.push_back(part);
  }
  return out;
}

}  // namespace

std::string parse_inspect_options(const util::Flags& flags, const std::vector<std::string>& topics, InspectOptions* o) {
  const auto& pos = flags.positional();
  if (pos.empty()) return "no command (see --help)";
  o->command = pos[0];
  static const std::set<std::string> kCommands = {"ls",     "echo",   "hz",     "bw",    "links",
                                                  "ticks",  "robots", "gossip", "record", "replay"};
  if (!kCommands.count(o->command)) {
    return "unknown command '" + o->command + "' (ls, echo, hz, bw, links, ticks, robots, gossip, record, replay)";
  }
  const auto unknown_topic = [&](const std::string& t) -> std::string {
    if (std::find(topics.begin(), topics.end(), t) != topics.end()) return "";
    std::string why = "unknown topic '" + t + "'; the swarm's topics:";
    for (const auto& k : topics) why += " " + k;
    return why;
  };
  if (o->command == "echo" || o->command == "record" || o->command == "replay") {
    if (pos.size() != 2) return o->command + " takes one " + (o->command == "echo" ? "topic" : "file");
    if (o->command == "echo") {
      o->topic = pos[1];
      if (auto why = unknown_topic(o->topic); !why.empty()) return why;
    } else {
      o->file = pos[1];
    }
  } else if (pos.size() != 1) {
    return o->command + " takes no argument ('" + pos[1] + "')";
  }
  uint64_t v = 0;
  if (flags.has("seconds")) {
    o->seconds = number_flag(flags, "seconds");
    if (!(o->seconds > 0)) return "--seconds takes a positive number";
  }
  if (flags.has("robot")) {
    if (!util::parse_u64(flags.get("robot"), &v)) return "--robot takes a robot id";
    o->robot = static_cast<int64_t>(v);
  }
  if (flags.has("receivers") && (!util::parse_u64(flags.get("receivers"), &o->receivers) || o->receivers > 1u << 16)) {
    return "--receivers takes a number of robots (0: all)";
  }
  if (flags.has("gossip-groups") && (!util::parse_u64(flags.get("gossip-groups"), &o->gossip_groups) ||
                                      o->gossip_groups == 0 || o->gossip_groups > 1u << 16)) {
    return "--gossip-groups takes a number of groups >= 1";
  }
  if (flags.has("count") && (!util::parse_u64(flags.get("count"), &o->count) || o->count == 0)) {
    return "--count takes a whole number >= 1";
  }
  if (flags.has("field")) o->fields = split_commas(flags.get("field"));
  if (flags.has("topic")) {
    for (const auto& t : split_commas(flags.get("topic"))) {
      if (auto why = unknown_topic(t); !why.empty()) return why;
      o->topics.push_back(t);
    }
  }
  if (flags.has("duty")) {
    o->duty = number_flag(flags, "duty");
    if (!(o->duty > 0 && o->duty <= 1)) return "--duty takes a share of the time in (0, 1]";
  }
  for (const auto& [name, out] : {std::pair<const char*, double*>{"rate", &o->rate},
                                  std::pair<const char*, double*>{"wait-readers", &o->wait_readers}}) {
    if (!flags.has(name)) continue;
    *out = number_flag(flags, name);
    if (!(*out >= 0)) return std::string("--") + name + " takes a number >= 0";
  }
  o->json = flags.has("json");
  o->csv = flags.has("csv");
  o->genes = flags.has("genes");
  o->dot = flags.get("dot");
  o->png = flags.get("png");
  if (o->json && o->csv) return "--json or --csv, not both";
  return "";
}

bool busy_topic(const std::string& t) {
  return t == "swarm_frame" || t == "swarm_motor" || t == "swarm_status" || t == "swarm_gossip";
}

std::vector<std::string> topics_for(const InspectOptions& o, const std::vector<std::string>& topics) {
  const std::string& c = o.command;
  if (c == "echo") return {o.topic};
  if (c == "hz" || c == "bw" || c == "record") return o.topics.empty() ? topics : o.topics;
  if (c == "links") return {"swarm_robot_stats"};
  // The world's once-a-second lockstep windows, not its status of every tick.
  if (c == "ticks") return {"swarm_lockstep"};
  if (c == "robots") return {"swarm_lockstep", "swarm_report", "swarm_robot_stats"};
  if (c == "gossip") return {"swarm_lockstep", "swarm_report", "swarm_robot_stats", "swarm_gossip"};
  return {};  // ls: discovery only
}

std::string render_view(const InspectOptions& o, const Views& views, const std::vector<ParticipantInfo>& participants,
                        const std::vector<EndpointInfo>& endpoints, double now) {
  std::ostringstream out;
  const std::string& c = o.command;
  if (c == "ls") {
    bool any = false;
    print_ls(out, ls_rows(participants, endpoints, &any), o.json);
  } else if (c == "hz" || c == "bw") {
    print_rows(out, rate_rows(views, now), o.json);
  } else if (c == "links") {
    print_rows(out, link_rows(views), o.json);
  } else if (c == "ticks") {
    const Json t = tick_summary(views);
    if (o.json) {
      print_rows(out, {t}, true);
    } else {
      print_ticks(out, t);
    }
  } else if (c == "robots") {
    print_rows(out, robot_rows(views, now), o.json,
               o.json ? std::vector<std::string>{}
                      : std::vector<std::string>{"robot", "present", "tick", "behind", "evaluations", "tau",
                                                 "fitness", "cache_fill", "gossip_in", "gossip_out", "gossip_lost",
                                                 "radio_dropped", "rejected"});
  } else if (c == "gossip") {
    const Json g = gossip_summary(views);
    if (o.json) {
      print_rows(out, {g}, true);
    } else {
      print_gossip(out, g);
    }
  }
  return out.str();
}

double replay_wait(int64_t first_ns, int64_t sample_ns, double rate, double elapsed) {
  if (!(rate > 0)) return 0;
  const double due = static_cast<double>(sample_ns - first_ns) / 1e9 / rate;
  return std::max(0.0, due - elapsed);
}

}  // namespace swarm::inspect
