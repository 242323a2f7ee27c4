#include "inspect/views.h"

#include <algorithm>
#include <set>
#include <sstream>
#include <tuple>

#include "core/saturating.h"
#include "inspect/endpoint_check.h"
#include "monitor/overlay.h"

namespace swarm::inspect {

int64_t robot_of(const InspectedSample& s) {
  if (auto* m = std::get_if<MotorCommand>(&s.message)) return m->robot_id;
  if (auto* r = std::get_if<EvaluationReport>(&s.message)) return r->robot_id;
  if (auto* r = std::get_if<RobotStats>(&s.message)) return r->robot_id;
  if (auto* j = std::get_if<JoinSample>(&s.message)) return j->robot_id;
  if (auto* g = std::get_if<GossipSample>(&s.message)) return g->msg.sender;
  return -1;
}

Json to_json(const InspectedSample& s, bool genes) {
  if (!s.why.empty()) return Json{{"hostile", s.why}};
  if (auto* v = std::get_if<Frame>(&s.message)) return to_json(*v);
  if (auto* v = std::get_if<MotorCommand>(&s.message)) return to_json(*v);
  if (auto* v = std::get_if<WorldStatus>(&s.message)) return to_json(*v);
  if (auto* v = std::get_if<EvaluationReport>(&s.message)) return to_json(*v);
  if (auto* v = std::get_if<RobotStats>(&s.message)) return to_json(*v);
  if (auto* v = std::get_if<LockstepWindow>(&s.message)) return to_json(*v);
  if (auto* v = std::get_if<ArenaView>(&s.message)) return to_json(*v);
  if (auto* v = std::get_if<JoinSample>(&s.message)) return join_json(v->nonce, v->robot_id, v->ready);
  if (auto* v = std::get_if<GossipSample>(&s.message)) {
    return gossip_json(v->msg, v->incarnation, v->seq, v->sent_ns, genes);
  }
  return Json::object();
}

bool Views::on_sample(const InspectedSample& s, double t) {
  rates.on_sample(s.topic, t, s.bytes);
  if (!s.why.empty()) {
    ++hostile;
    return hostile_by_topic[s.topic]++ == 0;
  }
  if (auto* st = std::get_if<WorldStatus>(&s.message); st && s.topic == "swarm_status") {
    world_tick = st->tick;
    robots = st->robots;
    have_status = true;
  } else if (auto* lw = std::get_if<LockstepWindow>(&s.message)) {
    ticks.add(*lw);
    world_tick = std::max(world_tick, lw->tick);
    robots = lw->robots;
    have_status = true;
  } else if (auto* r = std::get_if<EvaluationReport>(&s.message)) {
    reports[r->robot_id] = *r;
    ++evaluations_seen[r->robot_id];
    if (r->is_child) spread.on_birth(r->genome_id, r->robot_id, r->tick);
  } else if (auto* rs = std::get_if<RobotStats>(&s.message)) {
    links.on_stats(*rs);
    stats_at[rs->robot_id] = t;
  } else if (auto* g = std::get_if<GossipSample>(&s.message)) {
    std::vector<uint64_t> ids;
    for (const auto& item : g->msg.items) {
      for (const auto& genome : item.population) ids.push_back(genome.id);
    }
    spread.on_message(g->msg.sender, g->msg.destination, g->msg.sent_tick, ids);
  }
  return false;
}

std::vector<Json> ls_rows(std::vector<ParticipantInfo> parts, const std::vector<EndpointInfo>& eps,
                          bool* any_swarm) {
  std::vector<Json> rows;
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
  std::map<std::string, const ParticipantInfo*> by_guid;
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
  std::map<std::pair<std::string, std::string>, std::pair<int, int>> topics;  // (topic, type) -> (writers, readers)
  std::vector<Endpoint> check;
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
                     e.topic == "swarm_lockstep" || e.topic == "swarm_view"});
  }
  for (const auto& [k, n] : topics) {
    rows.push_back(Json{{"kind", "topic"}, {"topic", k.first}, {"type", k.second},
                        {"writers", n.first}, {"readers", n.second}});
  }
  for (const auto& p : check_endpoints(check)) {
    rows.push_back(Json{{"kind", "problem"}, {"problem", p.kind}, {"topic", p.topic},
                        {"writer", p.writer}, {"reader", p.reader}, {"why", p.why}});
  }
  return rows;
}

std::vector<Json> rate_rows(const Views& v, double now) {
  std::vector<Json> rows;
  for (const auto& r : v.rates.rows(now, v.topics)) {
    const auto hostile = v.hostile_by_topic.find(r.topic);
    rows.push_back(Json{{"topic", r.topic},
                        {"samples", r.samples},
                        {"rate_hz", r.rate_hz},
                        {"interval_min_ms", r.interval_min_ms},
                        {"interval_max_ms", r.interval_max_ms},
                        {"interval_std_ms", r.interval_std_ms},
                        {"bytes_per_s", r.bytes_per_s},
                        {"size_mean", r.size_mean},
                        {"size_max", r.size_max},
                        {"sampled", r.sampled},
                        {"bursts", r.bursts},
                        {"hostile", hostile != v.hostile_by_topic.end() ? hostile->second : 0}});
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

Json tick_summary(const Views& v) {
  const auto s = v.ticks.summary(5);
  Json slowest = Json::array();
  for (const auto& [robot, n] : s.slowest) slowest.push_back(Json{{"robot", robot}, {"last", n}});
  Json hist = Json::array();
  for (int k = 0; k < TickWatch::kBuckets; ++k) {
    if (s.histogram[k]) {
      hist.push_back(Json{{"from_us", k == 0 ? 0 : (uint64_t{1} << k)}, {"to_us", (uint64_t{2} << k)},
                          {"ticks", s.histogram[k]}});
    }
  }
  return Json{{"ticks", s.ticks},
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
              {"histogram", hist}};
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
      if (l.to == id) add_to(in, l.received), add_to(lost, l.lost);
      if (l.from == id) add_to(out, l.sent);
    }
    if (st != v.links.latest().end()) {
      const auto& s = st->second;
      r["tick"] = s.tick;
      r["behind"] = v.have_status && v.world_tick >= s.tick ? Json(v.world_tick - s.tick) : Json(nullptr);
      r["evaluations"] = s.evaluations;
      r["tau"] = s.mind.tau;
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

namespace {

// How many robots the overlay spans: the world's count, or more if
// reports name higher ids.
uint32_t overlay_size(const Views& v) {
  uint32_t n = v.have_status ? v.robots : 0;
  for (const auto& [id, r] : v.reports) n = std::max(n, id + 1);
  return n;
}

}  // namespace

Json gossip_summary(const Views& v) {
  // Who knows whom: each robot's latest report's cache.
  const uint32_t n = overlay_size(v);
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
  const auto ov = monitor::overlay_stats(peers);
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
  const auto sp = v.spread.summary(n);
  return Json{{"robots_reporting", v.reports.size()},
              {"components", ov.components},
              {"largest", ov.largest},
              {"min_in_degree", ov.min_in_degree},
              {"in_degrees", hist},
              {"item_age_mean", age_n ? age_sum / age_n : 0.0},
              {"spread_watched", sp.watched},
              {"new_genomes", sp.new_genomes},
              {"reached_half", sp.reached_half},
              {"spread_half_median_ticks", sp.half_median},
              {"spread_half_p90_ticks", sp.half_p90},
              {"reached_90", sp.reached_90},
              {"spread_90_median_ticks", sp.p90_median},
              {"spread_90_p90_ticks", sp.p90_p90},
              {"reached_all", sp.reached_all},
              {"spread_all_median_ticks", sp.all_median},
              {"spread_all_p90_ticks", sp.all_p90},
              {"exchanged", exchanged}};
}

std::string overlay_dot(const Views& v) {
  std::ostringstream f;
  f << "digraph overlay {\n  // i -> j: robot i's cache holds j's item\n";
  for (const auto& [id, r] : v.reports) {
    f << "  " << id << ";\n";
    for (uint32_t p : r.cache_peers) {
      if (p != id) f << "  " << id << " -> " << p << ";\n";
    }
  }
  f << "}\n";
  return f.str();
}

}  // namespace swarm::inspect
