// swarm_inspect: a DDS traffic inspector that knows the swarm (issue 15,
// docs/inspect.md). A passive participant on a live swarm's body and radio
// domains (common/dds_inspect.h); the views are the monitor's own watchers
// (monitor/tick_watch.h, monitor/link_watch.h, monitor/overlay.h) and
// inspect/'s, fed from the samples.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

#include "apps/process.h"
#include "common/dds_inspect.h"
#include "common/stop.h"
#include "inspect/endpoint_check.h"
#include "inspect/recording.h"
#include "inspect/sample_json.h"
#include "inspect/spread_watch.h"
#include "inspect/topic_rates.h"
#include "monitor/link_watch.h"
#include "monitor/overlay.h"
#include "monitor/tick_watch.h"

namespace {

using Clock = std::chrono::steady_clock;
using swarm::apps::since;
using swarm::inspect::Json;

constexpr const char* kUsage = R"(usage: swarm_inspect COMMAND [options]

Watches a live swarm's DDS traffic without disturbing it (best-effort
readers only). Commands:
  ls              participants (role, robot, host, pid, process), topics
                  with type names, readers and writers with QoS; flags
                  writers without readers and QoS mismatches
  echo TOPIC      decoded samples of TOPIC (swarm_frame, swarm_motor,
                  swarm_status, swarm_control, swarm_report,
                  swarm_robot_stats, swarm_lockstep, swarm_join,
                  swarm_join_reply, swarm_gossip)
  hz, bw          every topic at once: rate, interval min/max/std, bytes/s,
                  mean and largest sample (the same table)
  links           gossip per (from, to): sent, received, lost, duplicated,
                  reordered, one-way latency (as the robots count them)
  ticks           lockstep wait per tick (frame out to last motor in) as a
                  histogram, the slowest robots, deadlines missed, absent
  robots          one row per robot: tick, evaluations, tau, fitness, cache
                  fill, gossip in/out/lost, rejections by reason
  gossip          the overlay: who exchanged with whom, strongly connected
                  components, in-degrees, item ages, and how fast a new
                  genome spreads (ticks to half and to all of the robots)
  record FILE     samples (all topics, or --topic a,b) to FILE, as they
                  travelled (idl/recording.proto; docs/inspect.md)
  replay FILE     a recording back onto --domain (default 0), paced as it
                  was recorded (--rate X: X times as fast; 0: at once), for
                  the other commands to inspect

Options:
  --domain N        the swarm's DDS domain (body N, radio N+1; default 0 or
                    $SWARM_DOMAIN)
  --dds-config FILE Cyclone XML instead of the built-in loopback one
  --multicast       the built-in configuration with multicast on lo
  --seconds S       watch S seconds, print, exit (default: refresh every
                    second until Ctrl-C)
  --json            JSON Lines: one object per line
  --reliable        reliable readers on the body topics: nothing lost, but a
                    slow inspector then holds up the writers (for replays)
  echo: --robot K   only samples about robot K
        --field a.b[,c.d]  only these fields (dotted paths; items.0.robot)
        --count N   stop after N samples
        --csv       one CSV row per sample (header first)
        --genes     gossip with its genes (43 kB a message)
  gossip: --dot FILE  the overlay as Graphviz; --png FILE  rendered (Debian's
                    graphviz, `dot`)
  hz, bw, record: --topic a,b  only these topics (swarm_frame and swarm_motor
                    come every tick: on a unicast domain each reader of them
                    costs every robot one more send a tick)
  replay: --rate X  pace (default 1); --wait-readers S  wait up to S seconds
                    (default 5) for a reader before the first sample
  --help            this text
Exit status: 0 done, 1 no swarm seen (after --seconds, or 10 s) or a DDS
failure, 2 bad arguments.
)";

struct Options {
  std::string command, topic;
  double seconds = 0;  // 0: until Ctrl-C
  bool json = false, csv = false, genes = false;
  int64_t robot = -1;
  uint64_t count = 0;
  std::vector<std::string> fields;
  std::string dot, png;
  std::string file;                 // record, replay
  std::vector<std::string> topics;  // record --topic
  double rate = 1.0, wait_readers = 5.0;
};

// The robot a sample is about (-1: none, e.g. a frame or a status).
int64_t robot_of(const swarm::dds::InspectedSample& s) {
  using namespace swarm;
  if (auto* m = std::get_if<MotorCommand>(&s.message)) return m->robot_id;
  if (auto* r = std::get_if<EvaluationReport>(&s.message)) return r->robot_id;
  if (auto* r = std::get_if<RobotStats>(&s.message)) return r->robot_id;
  if (auto* j = std::get_if<dds::JoinSample>(&s.message)) return j->robot_id;
  if (auto* g = std::get_if<dds::GossipSample>(&s.message)) return g->msg.sender;
  return -1;
}

Json sample_json(const swarm::dds::InspectedSample& s, bool genes) {
  using namespace swarm;
  if (!s.why.empty()) return Json{{"hostile", s.why}};
  if (auto* v = std::get_if<Frame>(&s.message)) return inspect::to_json(*v);
  if (auto* v = std::get_if<MotorCommand>(&s.message)) return inspect::to_json(*v);
  if (auto* v = std::get_if<WorldStatus>(&s.message)) return inspect::to_json(*v);
  if (auto* v = std::get_if<EvaluationReport>(&s.message)) return inspect::to_json(*v);
  if (auto* v = std::get_if<RobotStats>(&s.message)) return inspect::to_json(*v);
  if (auto* v = std::get_if<LockstepWindow>(&s.message)) return inspect::to_json(*v);
  if (auto* v = std::get_if<dds::JoinSample>(&s.message)) return inspect::join_json(v->nonce, v->robot_id, v->ready);
  if (auto* v = std::get_if<dds::GossipSample>(&s.message)) {
    return inspect::gossip_json(v->msg, v->incarnation, v->seq, v->sent_ns, genes);
  }
  return Json::object();
}

// Everything the views need, fed from every sample.
struct Views {
  Views(double start, std::vector<std::string> read) : rates(start), topics(std::move(read)) {}
  swarm::inspect::TopicRates rates;
  std::vector<std::string> topics;  // those read
  swarm::monitor::TickWatch ticks;
  swarm::monitor::LinkWatch links;
  swarm::inspect::SpreadWatch spread{2.0};
  std::map<uint32_t, double> stats_at;                   // robot -> when its stats last came
  std::map<uint32_t, swarm::EvaluationReport> reports;  // latest per robot
  std::map<uint32_t, uint64_t> evaluations_seen;
  uint64_t world_tick = 0;  // from swarm_lockstep (or swarm_status, when read)
  uint32_t robots = 0;
  bool have_status = false;
  uint64_t hostile = 0;
  std::map<std::string, uint64_t> hostile_by_topic;

  void on_sample(const swarm::dds::InspectedSample& s, double t) {
    rates.on_sample(s.topic, t, s.bytes);
    if (!s.why.empty()) {
      ++hostile;
      if (hostile_by_topic[s.topic]++ == 0) {
        std::cerr << "swarm_inspect: " << s.topic << ": a sample fails the swarm's checks: " << s.why
                  << "\n";
      }
      return;
    }
    if (auto* st = std::get_if<swarm::WorldStatus>(&s.message); st && s.topic == "swarm_status") {
      world_tick = st->tick;
      robots = st->robots;
      have_status = true;
    } else if (auto* lw = std::get_if<swarm::LockstepWindow>(&s.message)) {
      ticks.add(*lw);
      world_tick = std::max(world_tick, lw->tick);
      robots = lw->robots;
      have_status = true;
    } else if (auto* r = std::get_if<swarm::EvaluationReport>(&s.message)) {
      reports[r->robot_id] = *r;
      ++evaluations_seen[r->robot_id];
    } else if (auto* rs = std::get_if<swarm::RobotStats>(&s.message)) {
      links.on_stats(*rs);
      stats_at[rs->robot_id] = t;
    } else if (auto* g = std::get_if<swarm::dds::GossipSample>(&s.message)) {
      std::vector<uint64_t> ids;
      for (const auto& item : g->msg.items) {
        for (const auto& genome : item.population) ids.push_back(genome.id);
      }
      spread.on_message(g->msg.sender, g->msg.destination, g->msg.sent_tick, ids, t);
    }
  }
};

// Which topics a command reads (the fewer, the lighter on the swarm).
std::vector<std::string> topics_for(const Options& o) {
  const std::string& c = o.command;
  if (c == "ls") return {};
  if (c == "echo") return {o.topic};
  if (c == "hz" || c == "bw") return o.topics.empty() ? swarm::dds::swarm_topics() : o.topics;
  if (c == "links") return {"swarm_robot_stats"};
  // The world's once-a-second lockstep windows, not its status of every tick.
  if (c == "ticks") return {"swarm_lockstep"};
  if (c == "robots") return {"swarm_lockstep", "swarm_report", "swarm_robot_stats"};
  if (c == "gossip") return {"swarm_lockstep", "swarm_report", "swarm_robot_stats", "swarm_gossip"};
  if (c == "record") return o.topics.empty() ? swarm::dds::swarm_topics() : o.topics;
  return {};
}

std::string num(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// A table: header and rows of cells, columns padded.
void print_table(std::ostream& out, const std::vector<std::string>& header,
                 const std::vector<std::vector<std::string>>& rows) {
  std::vector<size_t> w(header.size());
  for (size_t i = 0; i < header.size(); ++i) w[i] = header[i].size();
  for (const auto& r : rows) {
    for (size_t i = 0; i < r.size() && i < w.size(); ++i) w[i] = std::max(w[i], r[i].size());
  }
  auto line = [&](const std::vector<std::string>& r) {
    for (size_t i = 0; i < r.size(); ++i) {
      out << r[i] << std::string(w[i] - r[i].size() + (i + 1 < r.size() ? 2 : 0), ' ');
    }
    out << "\n";
  };
  line(header);
  for (const auto& r : rows) line(r);
}

// Prints `rows` (objects with the same keys) as JSON Lines or a table.
void print_rows(std::ostream& out, const std::vector<Json>& rows, bool json,
                const std::vector<std::string>& header = {}) {
  if (json) {
    for (const Json& r : rows) out << r.dump() << "\n";
    return;
  }
  std::vector<std::string> h = header;
  if (h.empty() && !rows.empty()) {
    for (auto it = rows[0].begin(); it != rows[0].end(); ++it) h.push_back(it.key());
  }
  std::vector<std::vector<std::string>> cells;
  for (const Json& r : rows) {
    std::vector<std::string> c;
    for (const auto& k : h) {
      const Json& v = r.contains(k) ? r[k] : Json(nullptr);
      c.push_back(v.is_number_float() ? num("%.3g", v.get<double>()) : swarm::inspect::text_of(v));
    }
    cells.push_back(std::move(c));
  }
  print_table(out, h, cells);
}

std::vector<Json> ls_rows(swarm::dds::DdsInspector& insp, bool* any_swarm) {
  std::vector<Json> rows;
  std::map<std::string, const swarm::dds::ParticipantInfo*> by_guid;
  auto parts = insp.participants();
  // A robot's body participant exists before its id is granted; its radio
  // participant, made after, carries the id: same host and pid.
  std::map<std::pair<std::string, int64_t>, int64_t> robot_of_process;
  for (const auto& p : parts) {
    if (p.swarm && p.identity.robot >= 0) robot_of_process[{p.identity.host, p.identity.pid}] = p.identity.robot;
  }
  for (auto& p : parts) {
    const auto it = robot_of_process.find({p.identity.host, p.identity.pid});
    if (p.swarm && p.identity.robot < 0 && it != robot_of_process.end()) p.identity.robot = it->second;
  }
  std::sort(parts.begin(), parts.end(), [](const auto& a, const auto& b) {
    return std::tie(a.domain, a.identity.role, a.identity.robot, a.guid) <
           std::tie(b.domain, b.identity.role, b.identity.robot, b.guid);
  });
  *any_swarm = false;
  for (const auto& p : parts) {
    by_guid[p.guid] = &p;
    if (p.swarm) *any_swarm = true;
    Json r{{"kind", "participant"}, {"domain", p.domain}, {"guid", p.guid}};
    if (p.swarm) {
      r["role"] = p.identity.role;
      r["robot"] = p.identity.robot >= 0 ? Json(p.identity.robot) : Json(nullptr);
      r["host"] = p.identity.host;
      r["pid"] = p.identity.pid;
      r["process"] = p.identity.process;
    } else {
      r["role"] = nullptr;
    }
    rows.push_back(std::move(r));
  }
  const auto eps = insp.endpoints();
  std::map<std::pair<std::string, std::string>, std::pair<int, int>> topics;  // (topic, type) -> (writers, readers)
  std::vector<swarm::inspect::Endpoint> check;
  for (const auto& e : eps) {
    auto& t = topics[{e.topic, e.type}];
    (e.writer ? t.first : t.second)++;
    const auto owner = by_guid.find(e.participant_guid);
    Json r{{"kind", e.writer ? "writer" : "reader"},
           {"domain", e.domain},
           {"topic", e.topic},
           {"type", e.type},
           {"reliability", e.reliable ? "reliable" : "best-effort"},
           {"durability", e.transient_local ? "transient-local" : "volatile"},
           {"history", e.keep_all ? "keep-all" : "keep-last " + std::to_string(e.depth)},
           {"partitions", e.partitions},
           {"participant", e.participant_guid}};
    if (owner != by_guid.end() && owner->second->swarm) {
      r["role"] = owner->second->identity.role;
      r["robot"] = owner->second->identity.robot >= 0 ? Json(owner->second->identity.robot) : Json(nullptr);
    }
    rows.push_back(std::move(r));
    check.push_back({e.guid, e.writer, e.topic, e.type, e.reliable, e.transient_local, e.partitions, false,
                     e.topic == "swarm_lockstep"});
  }
  for (const auto& [k, n] : topics) {
    rows.push_back(Json{{"kind", "topic"}, {"topic", k.first}, {"type", k.second},
                        {"writers", n.first}, {"readers", n.second}});
  }
  for (const auto& p : swarm::inspect::check_endpoints(check)) {
    rows.push_back(Json{{"kind", "problem"}, {"problem", p.kind}, {"topic", p.topic},
                        {"writer", p.writer}, {"reader", p.reader}, {"why", p.why}});
  }
  return rows;
}

void print_ls(std::ostream& out, const std::vector<Json>& rows, bool json) {
  if (json) return print_rows(out, rows, true);
  for (const char* kind : {"participant", "topic", "writer", "reader", "problem"}) {
    std::vector<Json> some;
    for (const Json& r : rows) {
      if (r["kind"] == kind) some.push_back(r);
    }
    if (some.empty()) continue;
    out << kind << "s (" << some.size() << ")\n";
    std::vector<std::string> h;
    if (std::string(kind) == "participant") h = {"domain", "role", "robot", "host", "pid", "process", "guid"};
    if (std::string(kind) == "topic") h = {"topic", "type", "writers", "readers"};
    if (std::string(kind) == "writer" || std::string(kind) == "reader") {
      h = {"domain", "topic", "role", "robot", "reliability", "durability", "history", "partitions"};
    }
    if (std::string(kind) == "problem") h = {"problem", "topic", "writer", "reader", "why"};
    print_rows(out, some, false, h);
    out << "\n";
  }
}

std::vector<Json> rate_rows(const Views& v, double now) {
  std::vector<Json> rows;
  for (const auto& r : v.rates.rows(now, v.topics)) {
    rows.push_back(Json{{"topic", r.topic},
                        {"samples", r.samples},
                        {"rate_hz", r.rate_hz},
                        {"interval_min_ms", r.interval_min_ms},
                        {"interval_max_ms", r.interval_max_ms},
                        {"interval_std_ms", r.interval_std_ms},
                        {"bytes_per_s", r.bytes_per_s},
                        {"size_mean", r.size_mean},
                        {"size_max", r.size_max},
                        {"hostile", v.hostile_by_topic.count(r.topic) ? v.hostile_by_topic.at(r.topic) : 0}});
  }
  return rows;
}

std::vector<Json> link_rows(const Views& v) {
  std::vector<Json> rows;
  for (const auto& r : v.links.rows()) {
    rows.push_back(Json{{"from", r.from},
                        {"to", r.to},
                        {"sent", r.sent},
                        {"received", r.received},
                        {"lost", r.lost},
                        {"loss", r.loss()},
                        {"duplicated", r.duplicated},
                        {"reordered", r.reordered},
                        {"latency_mean_us", r.latency_mean_us},
                        {"latency_max_us", r.latency_max_us}});
  }
  return rows;
}

std::vector<Json> tick_rows(const Views& v) {
  const auto s = v.ticks.summary(5);
  Json slowest = Json::array();
  for (const auto& [robot, n] : s.slowest) slowest.push_back(Json{{"robot", robot}, {"last", n}});
  Json hist = Json::array();
  for (int k = 0; k < swarm::monitor::TickWatch::kBuckets; ++k) {
    if (s.histogram[k]) {
      hist.push_back(Json{{"from_us", k == 0 ? 0 : (uint64_t{1} << k)}, {"to_us", (uint64_t{2} << k)}, {"ticks", s.histogram[k]}});
    }
  }
  return {Json{{"ticks", s.ticks},
               {"latency_mean_us", s.mean_us},
               {"latency_p50_us", s.p50_us},
               {"latency_p90_us", s.p90_us},
               {"latency_p99_us", s.p99_us},
               {"latency_max_us", s.max_us},
               {"deadlines_missed", s.deadlines_missed},
               {"robots", s.robots},
               {"present_min", s.present_min},
               {"present_last", s.present_last},
               {"slowest", slowest},
               {"histogram", hist}}};
}

void print_ticks(std::ostream& out, const Json& t) {
  out << "ticks " << t["ticks"] << "  wait per tick (frame out to last motor in): mean "
      << num("%.0f", t["latency_mean_us"].get<double>()) << " us, p50 <= " << t["latency_p50_us"]
      << ", p90 <= " << t["latency_p90_us"] << ", p99 <= " << t["latency_p99_us"] << ", max "
      << t["latency_max_us"] << " us\n"
      << "deadlines missed " << t["deadlines_missed"] << "  robots present " << t["present_last"]
      << "/" << t["robots"] << " (fewest " << t["present_min"] << ")\n";
  uint64_t most = 1;
  for (const Json& b : t["histogram"]) most = std::max<uint64_t>(most, b["ticks"].get<uint64_t>());
  for (const Json& b : t["histogram"]) {
    const auto n = b["ticks"].get<uint64_t>();
    char line[96];
    std::snprintf(line, sizeof line, "  %8llu-%-8llu us %8llu ",
                  static_cast<unsigned long long>(b["from_us"].get<uint64_t>()),
                  static_cast<unsigned long long>(b["to_us"].get<uint64_t>()),
                  static_cast<unsigned long long>(n));
    out << line << std::string(static_cast<size_t>(40 * n / most), '#') << "\n";
  }
  out << "slowest (motor came last):";
  for (const Json& s : t["slowest"]) out << " robot " << s["robot"] << " x" << s["last"];
  out << "\n";
}

std::vector<Json> robot_rows(const Views& v, double now) {
  std::set<uint32_t> ids;
  for (const auto& [id, s] : v.links.latest()) ids.insert(id);
  for (const auto& [id, r] : v.reports) ids.insert(id);
  const auto links = v.links.rows();
  std::vector<Json> rows;
  for (uint32_t id : ids) {
    Json r{{"robot", id}};
    const auto at = v.stats_at.find(id);
    r["present"] = at != v.stats_at.end() && now - at->second <= 3.0;  // stats come every second
    const auto st = v.links.latest().find(id);
    uint64_t in = 0, out = 0, lost = 0;
    for (const auto& l : links) {
      if (l.to == id) in += l.received, lost += l.lost;
      if (l.from == id) out += l.sent;
    }
    if (st != v.links.latest().end()) {
      const auto& s = st->second;
      r["tick"] = s.tick;
      r["behind"] = v.have_status && v.world_tick >= s.tick ? Json(v.world_tick - s.tick) : Json(nullptr);
      r["evaluations"] = s.evaluations;
      r["tau"] = s.tau;
      r["cache_fill"] = s.cache_fill;
      Json rej = Json::object();
      for (const auto& [name, n] : s.rejected) rej[name] = n;
      r["rejected"] = rej;
      r["radio_dropped"] = s.radio_dropped;
    }
    const auto rep = v.reports.find(id);
    r["fitness"] = rep != v.reports.end() ? Json(rep->second.fitness) : Json(nullptr);
    r["gossip_in"] = in;
    r["gossip_out"] = out;
    r["gossip_lost"] = lost;
    rows.push_back(std::move(r));
  }
  return rows;
}

// Runs Graphviz: dot -Tpng IN -o OUT. "" or why not.
std::string render_png(const std::string& in, const std::string& out) {
  const char* argv[] = {"dot", "-Tpng", in.c_str(), "-o", out.c_str(), nullptr};
  pid_t pid = 0;
  if (posix_spawnp(&pid, "dot", nullptr, nullptr, const_cast<char* const*>(argv), environ) != 0) {
    return "cannot run Graphviz's dot (apt-get install graphviz)";
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return "dot failed (exit " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")";
  }
  return "";
}

std::vector<Json> gossip_rows(const Views& v, std::string dot, const std::string& png) {
  std::string temp_dot;
  if (!png.empty() && dot.empty()) dot = temp_dot = png + ".dot";
  // Who knows whom: each robot's latest report's cache.
  uint32_t n = v.have_status ? v.robots : 0;
  for (const auto& [id, r] : v.reports) n = std::max(n, id + 1);
  std::vector<std::vector<uint32_t>> peers(n);
  std::vector<uint32_t> in_degree(n, 0);
  double age_sum = 0;
  uint32_t age_n = 0;
  for (const auto& [id, r] : v.reports) {
    peers[id] = r.cache_peers;
    for (uint32_t p : r.cache_peers) {
      if (p < n && p != id) ++in_degree[p];
    }
    age_sum += r.cache_age_mean;
    ++age_n;
  }
  const auto ov = swarm::monitor::overlay_stats(peers);
  std::map<uint32_t, uint32_t> degree_hist;
  for (uint32_t id = 0; id < n; ++id) {
    if (v.reports.count(id)) ++degree_hist[in_degree[id]];
  }
  Json hist = Json::array();
  for (const auto& [d, k] : degree_hist) hist.push_back(Json{{"in_degree", d}, {"robots", k}});
  Json exchanged = Json::array();
  for (const auto& l : v.links.rows()) {
    if (l.received > 0) exchanged.push_back(Json{{"from", l.from}, {"to", l.to}, {"received", l.received}});
  }
  if (!dot.empty()) {
    std::ofstream f(dot);
    f << "digraph overlay {\n  // i -> j: robot i's cache holds j's item\n";
    for (const auto& [id, r] : v.reports) {
      f << "  " << id << ";\n";
      for (uint32_t p : r.cache_peers) {
        if (p != id) f << "  " << id << " -> " << p << ";\n";
      }
    }
    f << "}\n";
    f.close();
    if (!f) std::cerr << "swarm_inspect: cannot write " << dot << "\n";
    if (!png.empty()) {
      if (auto why = render_png(dot, png); !why.empty()) std::cerr << "swarm_inspect: --png: " << why << "\n";
    }
    if (!temp_dot.empty()) std::remove(temp_dot.c_str());
  }
  const auto sp = v.spread.summary(n);
  return {Json{{"robots_reporting", v.reports.size()},
               {"components", ov.components},
               {"largest", ov.largest},
               {"min_in_degree", ov.min_in_degree},
               {"in_degrees", hist},
               {"item_age_mean", age_n ? age_sum / age_n : 0.0},
               {"new_genomes", sp.new_genomes},
               {"spread_half_median_ticks", sp.half_median},
               {"spread_half_p90_ticks", sp.half_p90},
               {"reached_all", sp.reached_all},
               {"spread_all_median_ticks", sp.all_median},
               {"spread_all_p90_ticks", sp.all_p90},
               {"exchanged", exchanged}}};
}

void print_gossip(std::ostream& out, const Json& g) {
  out << "overlay from " << g["robots_reporting"] << " robots' caches: " << g["components"]
      << " strongly connected component(s), largest " << g["largest"] << ", least in-degree "
      << g["min_in_degree"] << ", mean item age " << num("%.0f", g["item_age_mean"].get<double>())
      << " ticks\nin-degree distribution:";
  for (const Json& h : g["in_degrees"]) out << " " << h["in_degree"] << ":" << h["robots"];
  out << "\nlinks that carried gossip during the watch: " << g["exchanged"].size() << "\n";
  out << "new genomes seen: " << g["new_genomes"] << "; ticks to reach half the robots: median "
      << g["spread_half_median_ticks"] << ", p90 " << g["spread_half_p90_ticks"] << "; all ("
      << g["reached_all"] << " did): median " << g["spread_all_median_ticks"] << ", p90 "
      << g["spread_all_p90_ticks"] << "\n";
}

bool parse(const swarm::Flags& flags, Options* o) {
  const auto& pos = flags.positional();
  if (pos.empty()) {
    std::cerr << "swarm_inspect: no command (see --help)\n";
    return false;
  }
  o->command = pos[0];
  static const std::set<std::string> kCommands = {"ls",     "echo",   "hz",     "bw",    "links",
                                                  "ticks",  "robots", "gossip", "record", "replay"};
  if (!kCommands.count(o->command)) {
    std::cerr << "swarm_inspect: unknown command '" << o->command
              << "' (ls, echo, hz, bw, links, ticks, robots, gossip, record, replay)\n";
    return false;
  }
  const auto known_topic = [](const std::string& t) {
    const auto& all = swarm::dds::swarm_topics();
    if (std::find(all.begin(), all.end(), t) != all.end()) return true;
    std::cerr << "swarm_inspect: unknown topic '" << t << "'; the swarm's topics:";
    for (const auto& k : all) std::cerr << " " << k;
    std::cerr << "\n";
    return false;
  };
  if (o->command == "echo" || o->command == "record" || o->command == "replay") {
    if (pos.size() != 2) {
      std::cerr << "swarm_inspect: " << o->command << " takes one " << (o->command == "echo" ? "topic" : "file")
                << "\n";
      return false;
    }
    if (o->command == "echo") {
      o->topic = pos[1];
      if (!known_topic(o->topic)) return false;
    } else {
      o->file = pos[1];
    }
  } else if (pos.size() != 1) {
    std::cerr << "swarm_inspect: " << o->command << " takes no argument ('" << pos[1] << "')\n";
    return false;
  }
  uint64_t v = 0;
  if (flags.has("seconds")) {
    try {
      o->seconds = std::stod(flags.get("seconds"));
    } catch (const std::exception&) {
      o->seconds = -1;
    }
    if (!(o->seconds > 0)) {
      std::cerr << "swarm_inspect: --seconds takes a positive number\n";
      return false;
    }
  }
  if (flags.has("robot")) {
    if (!swarm::parse_u64(flags.get("robot"), &v)) {
      std::cerr << "swarm_inspect: --robot takes a robot id\n";
      return false;
    }
    o->robot = static_cast<int64_t>(v);
  }
  if (flags.has("count") && (!swarm::parse_u64(flags.get("count"), &o->count) || o->count == 0)) {
    std::cerr << "swarm_inspect: --count takes a whole number >= 1\n";
    return false;
  }
  if (flags.has("field")) {
    std::stringstream ss(flags.get("field"));
    std::string f;
    while (std::getline(ss, f, ',')) {
      if (!f.empty()) o->fields.push_back(f);
    }
  }
  if (flags.has("topic")) {
    std::stringstream ss(flags.get("topic"));
    std::string t;
    while (std::getline(ss, t, ',')) {
      if (t.empty()) continue;
      if (!known_topic(t)) return false;
      o->topics.push_back(t);
    }
  }
  for (const auto& [name, out] : {std::pair<const char*, double*>{"rate", &o->rate},
                                  std::pair<const char*, double*>{"wait-readers", &o->wait_readers}}) {
    if (!flags.has(name)) continue;
    try {
      *out = std::stod(flags.get(name));
    } catch (const std::exception&) {
      *out = -1;
    }
    if (!(*out >= 0)) {
      std::cerr << "swarm_inspect: --" << name << " takes a number >= 0\n";
      return false;
    }
  }
  o->json = flags.has("json");
  o->csv = flags.has("csv");
  o->genes = flags.has("genes");
  o->dot = flags.get("dot");
  o->png = flags.get("png");
  if (o->json && o->csv) {
    std::cerr << "swarm_inspect: --json or --csv, not both\n";
    return false;
  }
  return true;
}

int64_t wall_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// replay FILE: paced by the recorder's receive times (x --rate).
int replay(const Options& o, const swarm::dds::InspectDef& def) {
  swarm::inspect::RecordReader reader;
  if (auto why = reader.open(o.file); !why.empty()) {
    std::cerr << "swarm_inspect: " << why << "\n";
    return 2;
  }
  std::vector<std::string> topics(reader.header().topics().begin(), reader.header().topics().end());
  for (const auto& t : topics) {
    const auto& all = swarm::dds::swarm_topics();
    if (std::find(all.begin(), all.end(), t) == all.end()) {
      std::cerr << "swarm_inspect: " << o.file << ": unknown topic '" << t << "' in its header\n";
      return 2;
    }
  }
  try {
    swarm::dds::DdsReplayer out(def.domain, def.net, topics);
    // Someone to replay to: a reader of any recorded topic (bounded).
    const auto w0 = Clock::now();
    const auto any_reader = [&] {
      for (const auto& t : topics) {
        if (out.matched(t) > 0) return true;
      }
      return false;
    };
    while (!swarm::stop_requested() && !any_reader() && since(w0) < o.wait_readers) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));  // polling discovery, bounded
    }
    const auto t0 = Clock::now();
    int64_t first = -1;
    uint64_t n = 0;
    swarm::proto::RecordedSample s;
    std::string why;
    while (!swarm::stop_requested() && reader.next(&s, &why)) {
      if (first < 0) first = s.received_ns();
      if (o.rate > 0) {
        const double due = static_cast<double>(s.received_ns() - first) / 1e9 / o.rate;
        const double wait = due - since(t0);
        if (wait > 0) std::this_thread::sleep_for(std::chrono::duration<double>(wait));  // the pace asked for
      }
      if (auto err = out.write(s.topic(), s.cdr()); !err.empty()) {
        std::cerr << "swarm_inspect: " << o.file << ": sample " << n + 1 << ": " << err << "\n";
      }
      ++n;
    }
    out.wait_for_acks(DDS_SECS(2));
    if (!why.empty()) std::cerr << "swarm_inspect: " << why << " (replayed the " << n << " before it)\n";
    std::cerr << "swarm_inspect: replayed " << n << " samples from " << o.file << " onto domain "
              << def.domain << " in " << num("%.1f", since(t0)) << " s\n";
    return why.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "swarm_inspect: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  swarm::Flags flags({"domain", "dds-config", "seconds", "robot", "field", "count", "dot", "png", "topic", "rate",
                      "wait-readers"},
                     {"multicast", "json", "csv", "genes", "reliable"});
  if (auto err = flags.parse(argc, argv); !err.empty()) {
    std::cerr << "swarm_inspect: " << err << "\n";
    return 2;
  }
  if (flags.help()) {
    std::cout << kUsage;
    return 0;
  }
  Options o;
  if (!parse(flags, &o)) return 2;
  swarm::dds::InspectDef def;
  if (!swarm::apps::load_network_flags(flags, "swarm_inspect", &def.domain, &def.net)) return 2;
  def.topics = topics_for(o);
  def.keep_cdr = o.command == "record";
  def.reliable = flags.has("reliable");
  swarm::install_stop_handlers();
  if (o.command == "replay") return replay(o, def);
  const bool tty = isatty(STDOUT_FILENO) && !o.json && !o.csv;

  try {
    swarm::dds::DdsInspector insp(def);
    const auto t0 = Clock::now();
    swarm::inspect::RecordWriter recording;
    std::map<std::string, uint64_t> recorded;
    if (o.command == "record") {
      if (auto why = recording.open(o.file, def.domain, wall_ns(), def.topics); !why.empty()) {
        std::cerr << "swarm_inspect: " << why << "\n";
        return 1;
      }
    }
    std::string record_error;
    Views views(0.0, def.topics);
    // A swarm is there once a participant says so; without one after the
    // watch (or 10 s), we say so rather than print empty tables.
    const double give_up = o.seconds > 0 ? o.seconds : 10.0;
    bool swarm_seen = false;
    uint64_t echoed = 0;
    bool csv_header = false;
    auto last_view = Clock::now();
    const auto show = [&](bool final_view) {
      std::ostringstream out;
      const double now = since(t0);
      if (o.command == "ls") {
        bool any = false;
        print_ls(out, ls_rows(insp, &any), o.json);
      } else if (o.command == "hz" || o.command == "bw") {
        print_rows(out, rate_rows(views, now), o.json);
      } else if (o.command == "links") {
        print_rows(out, link_rows(views), o.json);
      } else if (o.command == "ticks") {
        const auto rows = tick_rows(views);
        if (o.json) print_rows(out, rows, true); else print_ticks(out, rows[0]);
      } else if (o.command == "robots") {
        print_rows(out, robot_rows(views, now), o.json,
                   o.json ? std::vector<std::string>{} :
                   std::vector<std::string>{"robot", "present", "tick", "behind", "evaluations", "tau", "fitness",
                                            "cache_fill", "gossip_in", "gossip_out", "gossip_lost",
                                            "radio_dropped", "rejected"});
      } else if (o.command == "gossip") {
        const auto rows = gossip_rows(views, final_view ? o.dot : "", final_view ? o.png : "");
        if (o.json) print_rows(out, rows, true); else print_gossip(out, rows[0]);
      }
      if (tty && !final_view) std::cout << "\033[H\033[2J";
      if (!o.json && o.seconds == 0) std::cout << "swarm_inspect " << o.command << " (" << num("%.0f", now) << " s)\n";
      std::cout << out.str() << std::flush;
    };

    const auto on_sample = [&](const swarm::dds::InspectedSample& s) {
      const double t = since(t0);
      swarm_seen = true;  // samples of the swarm's topics: a swarm is there
      views.on_sample(s, t);
      if (o.command == "record" && record_error.empty()) {
        record_error = recording.write(s.topic, s.source_ns, s.received_ns, s.cdr);
        ++recorded[s.topic];
      }
      if (o.command != "echo") return;
      if (o.count && echoed >= o.count) return;
      if (o.robot >= 0 && robot_of(s) != o.robot) return;
      Json j = sample_json(s, o.genes);
      if (!o.fields.empty()) {
        Json some = Json::object();
        for (const auto& f : o.fields) some[f] = swarm::inspect::pick(j, f);
        j = std::move(some);
      }
      ++echoed;
      if (o.json) {
        std::cout << j.dump() << "\n";
      } else if (o.csv) {
        const auto cells = swarm::inspect::flatten(j);
        if (!csv_header) {
          for (size_t i = 0; i < cells.size(); ++i) std::cout << (i ? "," : "") << swarm::inspect::csv_cell(cells[i].first);
          std::cout << "\n";
          csv_header = true;
        }
        for (size_t i = 0; i < cells.size(); ++i) {
          std::cout << (i ? "," : "") << swarm::inspect::csv_cell(swarm::inspect::text_of(cells[i].second));
        }
        std::cout << "\n";
      } else {
        std::cout << s.topic;
        for (const auto& [k, v] : swarm::inspect::flatten(j)) std::cout << "  " << k << "=" << swarm::inspect::text_of(v);
        std::cout << "\n";
      }
    };

    while (!swarm::stop_requested()) {
      const double now = since(t0);
      if (o.seconds > 0 && now >= o.seconds) break;
      if (!swarm_seen) {
        bool any = false;
        for (const auto& p : insp.participants()) any = any || (p.swarm && p.identity.role != "inspect");
        swarm_seen = any;
        if (!swarm_seen && now >= give_up) break;
      }
      insp.poll(DDS_MSECS(100), on_sample);
      if (o.command == "record") {
        // Nothing lost on a fault: what was taken is on disk after each poll.
        if (record_error.empty()) record_error = recording.flush();
        if (!record_error.empty()) {
          std::cerr << "swarm_inspect: " << record_error << "\n";
          return 1;
        }
        if (since(last_view) >= 1.0 && isatty(STDERR_FILENO)) {
          last_view = Clock::now();
          std::cerr << "\rrecorded " << recording.samples() << " samples" << std::flush;
        }
      } else if (o.command == "echo") {
        std::cout << std::flush;
        if (o.count && echoed >= o.count) break;
      } else if (o.seconds == 0 && swarm_seen && since(last_view) >= 1.0) {
        last_view = Clock::now();
        show(false);
      }
    }
    if (!swarm_seen) {
      std::cerr << "swarm_inspect: no swarm on domain " << def.domain << " (no participant of the swarm after "
                << num("%.0f", give_up) << " s)\n";
      return 1;
    }
    if (o.command == "record") {
      insp.poll(0, on_sample);  // what came with the stop
      if (record_error.empty()) record_error = recording.flush();
      if (!record_error.empty()) {
        std::cerr << "swarm_inspect: " << record_error << "\n";
        return 1;
      }
      std::cerr << (isatty(STDERR_FILENO) ? "\r" : "") << "swarm_inspect: recorded "
                << recording.samples() << " samples to " << o.file << " in " << num("%.1f", since(t0))
                << " s:";
      for (const auto& [t, n] : recorded) std::cerr << " " << t << " " << n;
      std::cerr << "\n";
      if (o.json) {
        Json j{{"file", o.file}, {"samples", recording.samples()}, {"topics", Json(recorded)}};
        std::cout << j.dump() << "\n";
      }
    } else if (o.command != "echo") {
      show(true);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "swarm_inspect: " << e.what() << "\n";
    return 1;
  }
}
