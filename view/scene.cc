#include "view/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "view/sight.h"

namespace swarm::view {
namespace {

// A robot moves at most a few units a tick: a longer step between two trail
// points is a robot put elsewhere (a restart), not a path.
constexpr float kTrailBreak = 60.0f;

Style fill(Rgb c, float alpha = 1) { return {c, c, true, false, 1, alpha, false}; }
Style stroke(Rgb c, float px, float alpha = 1, bool dashed = false) { return {c, c, false, true, px, alpha, dashed}; }

void line(Scene* s, double ax, double ay, double bx, double by, Style st, int robot = -1) {
  s->items.push_back({Item::Kind::kLine, {float(ax), float(ay), float(bx), float(by)}, 0, st, robot});
}

void arena(const ArenaShape& shape, Scene* s) {
  for (const auto& b : shape.boxes) {
    Style st = fill(kBox);
    st.stroked = true;
    st.stroke = kWall;
    s->items.push_back({Item::Kind::kRect, {b[0], b[1], b[2], b[3]}, 0, st, -1});
  }
  for (const auto& w : shape.walls) line(s, w[0], w[1], w[2], w[3], stroke(kWall, 2.5f));
  s->items.push_back({Item::Kind::kRect, {0, 0, shape.width, shape.height}, 0, stroke(kBoundary, 2), -1});
}

void trail_paths(const Trails& t, const ArenaView& v, const SceneDef& def, Scene* s) {
  for (size_t i = 0; i < t.robots() && i < v.bodies.size(); ++i) {
    const MindInView* mind = i < v.minds.size() ? &v.minds[i] : nullptr;
    const Style st = stroke(robot_colour(def.scale, v.bodies[i], mind), 1.2f, 0.45f);
    Item path{Item::Kind::kPath, {}, 0, st, -1};
    const TrailPoint* last = nullptr;
    for (const auto& p : t.of(i)) {
      if (last && std::hypot(p.x - last->x, p.y - last->y) > kTrailBreak) {
        if (path.xy.size() >= 4) s->items.push_back(path);
        path.xy.clear();
      }
      path.xy.insert(path.xy.end(), {p.x, p.y});
      last = &p;
    }
    if (path.xy.size() >= 4) s->items.push_back(std::move(path));
  }
}

void gossip_lines(const std::vector<Link>& links, const ArenaView& v, Scene* s) {
  uint64_t most = 0;
  for (const auto& l : links) most = std::max(most, l.messages);
  for (const auto& l : links) {
    if (l.from >= v.bodies.size() || l.to >= v.bodies.size() || l.messages == 0) continue;
    const auto &a = v.bodies[l.from], &b = v.bodies[l.to];
    line(s, a.x, a.y, b.x, b.y, stroke(kGossip, 1, 0.15f + 0.6f * float(l.messages) / float(most)));
  }
}

void rays(const ArenaView& v, size_t i, Scene* s) {
  const Sight sight = sight_of(v, i);
  const BodyInView& b = v.bodies[i];
  for (int j = 0; j < kRayCount; ++j) {
    const double a = b.heading + kRayAnglesDeg[j] * (M_PI / 180.0);
    const double c = std::cos(a), sn = std::sin(a);
    line(s, b.x, b.y, b.x + c * sight.proximity[j], b.y + sn * sight.proximity[j], stroke(kProximityRay, 1.5f));
    line(s, b.x, b.y, b.x + c * sight.plant[j], b.y + sn * sight.plant[j], stroke(kPlantRay, 1.5f, 1, true));
  }
  if (sight.smelled_plant >= 0) {
    const auto& p = v.plants[sight.smelled_plant];
    line(s, b.x, b.y, p[0], p[1], stroke(kSmell, 1.2f, 0.8f, true));
  }
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

std::vector<std::string> caption(const ArenaView& v, const SceneDef& def) {
  std::vector<std::string> out;
  out.push_back("tick " + std::to_string(v.tick) + "   season " + std::to_string(v.season) + "   " +
                std::to_string(v.bodies.size()) + " robots   " + std::to_string(v.plants.size()) + " plants");
  if (def.selected < 0 || size_t(def.selected) >= v.bodies.size()) return out;
  const BodyInView& b = v.bodies[def.selected];
  out.push_back("robot " + std::to_string(def.selected) + ": plants " + std::to_string(b.plants_eaten) +
                ", collisions " + std::to_string(b.collisions) + ", wheels " + number(b.left) + " " +
                number(b.right));
  if (size_t(def.selected) < v.minds.size()) {
    const MindInView& m = v.minds[def.selected];
    out.push_back("tau " + std::to_string(m.tau) + " (" + std::to_string(m.evaluation_ticks) + " ticks, " +
                  std::to_string(m.evaluation_plants) + " plants), fitness " + number(m.fitness) + ", sigma " +
                  number(m.sigma) + ", genome " + std::to_string(m.genome_id) + ", lineage " +
                  std::to_string(m.lineage));
  }
  return out;
}

}  // namespace

Scene make_scene(const ArenaView& v, const SceneDef& def, const Trails* trails, const std::vector<Link>& links) {
  Scene s;
  s.width = v.shape.width;
  s.height = v.shape.height;
  arena(v.shape, &s);
  const Rgb plant = plant_colour(v.season);
  for (const auto& p : v.plants) s.items.push_back({Item::Kind::kDisc, {p[0], p[1]}, v.shape.plant_radius, fill(plant), -1});
  if (def.gossip) gossip_lines(links, v, &s);
  if (def.trails && trails) trail_paths(*trails, v, def, &s);
  const bool selected = def.selected >= 0 && size_t(def.selected) < v.bodies.size();
  if (selected) rays(v, def.selected, &s);
  const float r = v.shape.robot_diameter / 2;
  for (size_t i = 0; i < v.bodies.size(); ++i) {
    const BodyInView& b = v.bodies[i];
    const MindInView* mind = i < v.minds.size() ? &v.minds[i] : nullptr;
    Style st = fill(robot_colour(def.scale, b, mind));
    st.stroked = true;
    st.stroke = kOutline;
    s.items.push_back({Item::Kind::kDisc, {b.x, b.y}, r, st, int(i)});
    line(&s, b.x, b.y, b.x + r * std::cos(b.heading), b.y + r * std::sin(b.heading), stroke(kOutline, 1.5f), int(i));
  }
  if (selected) {
    const BodyInView& b = v.bodies[def.selected];
    s.items.push_back({Item::Kind::kDisc, {b.x, b.y}, r * 2.2f, stroke(kOutline, 1.5f), def.selected});
  }
  s.legend = legend(def.scale, v);
  s.caption = caption(v, def);
  return s;
}

}  // namespace swarm::view
