#include "world_server/world_view.h"

namespace swarm::world {

ArenaShape arena_shape(const WorldDef& def) {
  ArenaShape s;
  const auto f = [](double v) { return static_cast<float>(v); };
  s.width = f(def.arena.width);
  s.height = f(def.arena.height);
  for (const Box& b : def.arena.boxes) s.boxes.push_back({f(b.x0), f(b.y0), f(b.x1), f(b.y1)});
  for (const WallSegment& w : def.arena.walls) s.walls.push_back({f(w.a.x), f(w.a.y), f(w.b.x), f(w.b.y)});
  s.robot_diameter = f(def.body.diameter);
  s.plant_radius = f(def.plants.radius);
  s.proximity_range = f(def.body.proximity_range);
  s.plant_ray_range = f(def.body.plant_ray_range);
  s.smell_range = f(def.body.smell_range);
  return s;
}

ArenaView arena_view(const World& w, bool with_shape) {
  ArenaView v;
  v.tick = w.tick();
  v.season = w.season();
  if (with_shape) v.shape = arena_shape(w.def());
  const size_t n = w.poses().size();
  v.bodies.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Pose& p = w.poses()[i];
    const Motor m = w.applied_wheels(i);
    BodyInView& b = v.bodies[i];
    b.x = static_cast<float>(p.x);
    b.y = static_cast<float>(p.y);
    b.heading = static_cast<float>(p.heading);
    b.left = m.left;
    b.right = m.right;
    b.collisions = w.collisions()[i];
    b.collided = w.collided(i);
    b.plants_eaten = w.plants_eaten_total()[i];
  }
  v.plants.reserve(w.plants().size());
  for (const Vec2& p : w.plants()) v.plants.push_back({static_cast<float>(p.x), static_cast<float>(p.y)});
  return v;
}

}  // namespace swarm::world
