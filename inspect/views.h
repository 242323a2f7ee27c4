#pragma once
// swarm_inspect's views (docs/inspect.md): what every command shows, made
// from the samples and discovery data it saw (core/inspected.h). The
// watchers are the monitor's own (core/tick_watch.h, link_watch.h,
// overlay.h) and inspect/'s; each view is rows of JSON, which
// inspect/print.h prints as JSON Lines or a table. Pure: no DDS here.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/inspected.h"
#include "inspect/sample_json.h"
#include "inspect/spread_watch.h"
#include "inspect/topic_rates.h"
#include "monitor/link_watch.h"
#include "core/tick_watch.h"

namespace swarm::inspect {

// The robot a sample is about (-1: none, e.g. a frame or a status).
int64_t robot_of(const InspectedSample& s);
// A sample as `echo` shows it; a hostile one as {"hostile": why}.
Json to_json(const InspectedSample& s, bool genes);

// Everything the views need, fed from every sample.
struct Views {
  // `read`: the topics the command reads (the rate table's rows);
  // `receivers`: the gossip read is that to robots below this id (0: all).
  explicit Views(std::vector<std::string> read, uint32_t receivers = 0)
      : rates(0.0), topics(std::move(read)), spread(receivers) {}

  // A sample seen `t_s` seconds into the watch. True when it is the first
  // of its topic to fail the swarm's checks (the caller says so, once).
  bool on_sample(const InspectedSample& s, double t_s);

  TopicRates rates;
  std::vector<std::string> topics;
  TickWatch ticks;
  monitor::LinkWatch links;
  SpreadWatch spread;
  std::map<uint32_t, double> stats_at;           // robot -> when its stats last came
  std::map<uint32_t, EvaluationReport> reports;  // latest per robot
  std::map<uint32_t, uint64_t> evaluations_seen;
  uint64_t world_tick = 0;  // from swarm_lockstep (or swarm_status, when read)
  uint32_t robots = 0;
  bool have_status = false;
  uint64_t hostile = 0;
  std::map<std::string, uint64_t> hostile_by_topic;
};

// ls: a row per participant (with the robot of its process), endpoint,
// topic (writers, readers) and problem (inspect/endpoint_check.h), each
// with "kind". `any_swarm`: some participant carries a swarm identity.
std::vector<Json> ls_rows(std::vector<ParticipantInfo> participants,
                          const std::vector<EndpointInfo>& endpoints, bool* any_swarm);
// hz, bw: a row per topic read (then any other seen); "sampled" when the
// topic was read in bursts (TopicRates).
std::vector<Json> rate_rows(const Views& v, double now_s);
// links: a row per (from, to), as the receiving robots count them.
std::vector<Json> link_rows(const Views& v);
// ticks: one summary of the lockstep windows seen.
Json tick_summary(const Views& v);
// robots: a row per robot that sent stats or a report; "present" when its
// stats (once a second) came in the last 3 s.
std::vector<Json> robot_rows(const Views& v, double now_s);
// gossip: the overlay from the latest reports' caches, in-degrees, item
// ages, links that carried gossip, and the spread of new genomes.
Json gossip_summary(const Views& v);
// The overlay as Graphviz: i -> j when robot i's cache holds j's item.
std::string overlay_dot(const Views& v);

}  // namespace swarm::inspect
