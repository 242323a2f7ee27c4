#include "view/sight.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "world_server/geometry.h"

namespace swarm::view {
namespace {

using world::Vec2;
namespace geom = world::geom;

// The boxes' edges and the thin walls, and the boundary when asked.
std::vector<geom::Seg> segments(const ArenaShape& s, bool boundary = true) {
  std::vector<geom::Seg> out;
  auto add = [&out](double ax, double ay, double bx, double by) {
    if (ax != bx || ay != by) out.push_back(geom::make_seg({ax, ay}, {bx, by}, false));
  };
  if (boundary) {
    add(0, 0, s.width, 0);
    add(s.width, 0, s.width, s.height);
    add(s.width, s.height, 0, s.height);
    add(0, s.height, 0, 0);
  }
  for (const auto& b : s.boxes) {
    add(b[0], b[1], b[2], b[1]);
    add(b[2], b[1], b[2], b[3]);
    add(b[2], b[3], b[0], b[3]);
    add(b[0], b[3], b[0], b[1]);
  }
  for (const auto& w : s.walls) add(w[0], w[1], w[2], w[3]);
  return out;
}

}  // namespace

Sight sight_of(const ArenaView& v, size_t robot) {
  const ArenaShape& s = v.shape;
  const BodyInView& me = v.bodies[robot];
  const Vec2 p{me.x, me.y};
  const double r = s.robot_diameter / 2;
  const auto walls = segments(s);
  Sight out;
  for (int j = 0; j < kRayCount; ++j) {
    const double a = me.heading + kRayAnglesDeg[j] * (M_PI / 180.0);
    const Vec2 u{std::cos(a), std::sin(a)};
    double best = r + s.proximity_range;
    for (const auto& w : walls) best = geom::ray_seg(p, u, w, best);
    for (size_t k = 0; k < v.bodies.size(); ++k) {
      if (k != robot) best = geom::ray_circle(p, u, {v.bodies[k].x, v.bodies[k].y}, r, best);
    }
    out.proximity[j] = best;
    best = r + s.plant_ray_range;
    for (const auto& pl : v.plants) best = geom::ray_circle(p, u, {pl[0], pl[1]}, s.plant_radius, best);
    out.plant[j] = best;
  }
  const double reach = r + s.smell_range;
  double nearest = reach * reach;
  for (size_t k = 0; k < v.plants.size(); ++k) {
    const double d2 = geom::norm2(Vec2{v.plants[k][0], v.plants[k][1]} - p);
    if (d2 < nearest) {
      nearest = d2;
      out.smelled_plant = static_cast<int>(k);
    }
  }
  return out;
}

double interior_wall_distance(const ArenaShape& s, double x, double y) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& w : segments(s, false)) best = std::min(best, geom::dist2_point_seg({x, y}, w));
  return std::sqrt(best);
}

}  // namespace swarm::view
