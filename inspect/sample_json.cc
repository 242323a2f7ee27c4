#include "inspect/sample_json.h"

namespace swarm::inspect {

Json to_json(const Frame& f) {
  Json sensors = Json::array();
  for (const Sensors& s : f.sensors) sensors.push_back(Json(std::vector<float>(s.begin(), s.end())));
  return Json{{"tick", f.tick},
              {"season", f.season},
              {"robots", f.sensors.size()},
              {"sensors", sensors},
              {"plants_eaten", f.plants_eaten}};
}

Json to_json(const MotorCommand& m) {
  return Json{{"robot", m.robot_id},
              {"tick", m.tick},
              {"left", m.motor.left},
              {"right", m.motor.right},
              {"reported", m.reported}};
}

Json to_json(const WorldStatus& s) {
  return Json{{"tick", s.tick},
              {"season", s.season},
              {"robots", s.robots},
              {"robots_present", s.robots_present},
              {"plants_eaten_total", s.plants_eaten_total},
              {"collisions_total", s.collisions_total},
              {"reports_total", s.reports_total},
              {"finished", s.finished},
              {"tick_latency_us", s.tick_latency_us},
              {"slowest_robot", s.slowest_robot == WorldStatus::kNoRobot ? Json(nullptr) : Json(s.slowest_robot)},
              {"deadlines_missed", s.deadlines_missed}};
}

Json to_json(const EvaluationReport& r) {
  return Json{{"robot", r.robot_id},
              {"tick", r.tick},
              {"tau", r.tau},
              {"fitness", r.fitness},
              {"plants", r.plants},
              {"is_child", r.is_child},
              {"genome_id", r.genome_id},
              {"parent_a", r.parent_a},
              {"parent_b", r.parent_b},
              {"genome_fitness", r.genome_fitness},
              {"genome_evaluations", r.genome_evaluations},
              {"cache_fill", r.cache_fill},
              {"gossip_sent", r.gossip_sent},
              {"gossip_received", r.gossip_received},
              {"gossip_rejected", r.gossip_rejected},
              {"cache_peers", r.cache_peers},
              {"cache_age_mean", r.cache_age_mean}};
}

Json to_json(const RobotStats& s) {
  Json links = Json::array();
  for (const LinkCount& c : s.links) {
    links.push_back(Json{{"peer", c.peer},
                         {"sent", c.sent},
                         {"received", c.received},
                         {"lost", c.lost},
                         {"duplicated", c.duplicated},
                         {"reordered", c.reordered},
                         {"latency_mean_us", c.latency_mean_us()},
                         {"latency_max_us", c.latency_max_us}});
  }
  Json rejected = Json::object();
  for (const auto& [name, n] : s.rejected) rejected[name] = n;
  return Json{{"robot", s.robot_id},
              {"tick", s.tick},
              {"evaluations", s.evaluations},
              {"mind", Json{{"tau", s.mind.tau},
                            {"evaluation_ticks", s.mind.evaluation_ticks},
                            {"evaluation_plants", s.mind.evaluation_plants},
                            {"fitness", s.mind.fitness},
                            {"sigma", s.mind.sigma},
                            {"genome_id", s.mind.genome_id},
                            {"lineage", s.mind.lineage}}},
              {"cache_fill", s.cache_fill},
              {"radio_dropped", s.radio_dropped},
              {"links", links},
              {"rejected", rejected},
              {"faults", Json{{"sent", s.faults.sent},
                              {"dropped_loss", s.faults.dropped_loss},
                              {"dropped_down", s.faults.dropped_down},
                              {"dropped_partition", s.faults.dropped_partition},
                              {"duplicated", s.faults.duplicated},
                              {"forwarded", s.faults.forwarded},
                              {"delivered", s.faults.delivered},
                              {"reordered", s.faults.reordered}}}};
}

Json to_json(const LockstepWindow& w) {
  Json last = Json::array();
  for (const auto& [robot, n] : w.last) last.push_back(Json{{"robot", robot}, {"ticks", n}});
  return Json{{"tick", w.tick},
              {"ticks", w.ticks},
              {"sum_us", w.sum_us},
              {"max_us", w.max_us},
              {"histogram", w.histogram},
              {"last", last},
              {"deadlines_missed", w.deadlines_missed},
              {"robots", w.robots},
              {"present_min", w.present_min},
              {"present_max", w.present_max},
              {"present_last", w.present_last}};
}

Json to_json(const ArenaView& v) {
  const ArenaShape& s = v.shape;
  Json bodies = Json::array();
  for (const BodyInView& b : v.bodies) {
    bodies.push_back(Json{{"x", b.x},
                          {"y", b.y},
                          {"heading", b.heading},
                          {"left", b.left},
                          {"right", b.right},
                          {"collided", b.collided},
                          {"collisions", b.collisions},
                          {"plants_eaten", b.plants_eaten}});
  }
  Json minds = Json::array();
  for (const MindInView& m : v.minds) {
    minds.push_back(Json{{"tau", m.tau},
                         {"evaluation_ticks", m.evaluation_ticks},
                         {"evaluation_plants", m.evaluation_plants},
                         {"fitness", m.fitness},
                         {"sigma", m.sigma},
                         {"genome_id", m.genome_id},
                         {"lineage", m.lineage}});
  }
  return Json{{"tick", v.tick},
              {"season", v.season},
              {"shape", Json{{"width", s.width},
                             {"height", s.height},
                             {"boxes", s.boxes},
                             {"walls", s.walls},
                             {"robot_diameter", s.robot_diameter},
                             {"plant_radius", s.plant_radius},
                             {"proximity_range", s.proximity_range},
                             {"plant_ray_range", s.plant_ray_range},
                             {"smell_range", s.smell_range}}},
              {"bodies", bodies},
              {"plants", v.plants},
              {"minds", minds}};
}

Json join_json(uint64_t nonce, uint32_t robot_id, bool ready) {
  return Json{{"nonce", nonce},
              {"robot", robot_id == kAnyRobotId ? Json("any") : Json(robot_id)},
              {"ready", ready}};
}

Json gossip_json(const GossipMessage& m, uint32_t incarnation, uint64_t seq, int64_t sent_ns,
                 bool genes) {
  Json items = Json::array();
  for (const CacheItem& it : m.items) {
    Json pop = Json::array();
    for (const GenomeRecord& g : it.population) {
      Json gj{{"id", g.id},
              {"parent_a", g.parent_a},
              {"parent_b", g.parent_b},
              {"lineage", g.lineage},
              {"fitness", g.fitness},
              {"evaluations", g.evaluations}};
      if (genes) gj["genes"] = g.genes;
      pop.push_back(std::move(gj));
    }
    items.push_back(Json{{"robot", it.robot_id},
                         {"age", m.sent_tick >= it.timestamp ? Json(m.sent_tick - it.timestamp) : Json(nullptr)},
                         {"genomes", pop}});
  }
  return Json{{"kind", m.kind == GossipKind::kRequest ? "request" : "reply"},
              {"from", m.sender},
              {"to", m.destination},
              {"exchange", m.exchange_id},
              {"sent_tick", m.sent_tick},
              {"incarnation", incarnation},
              {"seq", seq},
              {"sent_ns", sent_ns},
              {"items", items}};
}

Json pick(const Json& j, const std::string& dotted) {
  const Json* at = &j;
  size_t start = 0;
  while (start <= dotted.size()) {
    const size_t dot = dotted.find('.', start);
    const std::string key = dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (at->is_object()) {
      const auto it = at->find(key);
      if (it == at->end()) return nullptr;
      at = &*it;
    } else if (at->is_array()) {
      size_t used = 0;
      unsigned long k = 0;
      try {
        k = std::stoul(key, &used);
      } catch (const std::exception&) {
        return nullptr;
      }
      if (used != key.size() || k >= at->size()) return nullptr;
      at = &(*at)[k];
    } else {
      return nullptr;
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return *at;
}

namespace {

bool all_scalars(const Json& a) {
  for (const Json& v : a) {
    if (v.is_structured()) return false;
  }
  return true;
}

void flatten_into(const Json& j, const std::string& prefix,
                  std::vector<std::pair<std::string, Json>>& out) {
  if (j.is_object() && !j.empty()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      flatten_into(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
    }
  } else if (j.is_array() && !all_scalars(j)) {
    for (size_t i = 0; i < j.size(); ++i) flatten_into(j[i], prefix + "." + std::to_string(i), out);
  } else {
    out.emplace_back(prefix, j);
  }
}

}  // namespace

std::vector<std::pair<std::string, Json>> flatten(const Json& j) {
  std::vector<std::pair<std::string, Json>> out;
  flatten_into(j, "", out);
  return out;
}

std::string text_of(const Json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

}  // namespace swarm::inspect
