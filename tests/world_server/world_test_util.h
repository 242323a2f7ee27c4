#pragma once
// Helpers for the world tests: tiny hand-made worlds with robots and plants
// placed exactly, and exact geometry checks independent of the library's grid.

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/rng.h"
#include "world_server/world.h"

namespace swarm::world::testing {

// An empty square arena (boundary only), season 1, `robots` robots.
inline WorldDef tiny_def(int robots, double side = 200.0) {
  WorldDef def;
  def.robot_count = robots;
  def.arena = ArenaDef{side, side, {}, {}};
  return def;
}

inline double dist_point_segment(Vec2 p, Vec2 a, Vec2 b) {
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double len2 = ex * ex + ey * ey;
  double w = ((p.x - a.x) * ex + (p.y - a.y) * ey) / len2;
  w = std::clamp(w, 0.0, 1.0);
  const double dx = p.x - (a.x + w * ex), dy = p.y - (a.y + w * ey);
  return std::sqrt(dx * dx + dy * dy);
}

// Every wall of the arena as segments: boundary, box edges, thin walls.
inline std::vector<WallSegment> all_segments(const ArenaDef& a) {
  std::vector<WallSegment> s = {{{0, 0}, {a.width, 0}},
                                {{a.width, 0}, {a.width, a.height}},
                                {{a.width, a.height}, {0, a.height}},
                                {{0, a.height}, {0, 0}}};
  for (const Box& b : a.boxes) {
    s.push_back({{b.x0, b.y0}, {b.x1, b.y0}});
    s.push_back({{b.x1, b.y0}, {b.x1, b.y1}});
    s.push_back({{b.x1, b.y1}, {b.x0, b.y1}});
    s.push_back({{b.x0, b.y1}, {b.x0, b.y0}});
  }
  for (const WallSegment& w : a.walls) s.push_back(w);
  return s;
}

// Distance from p to the nearest interior wall (box edge or thin wall).
inline double dist_to_interior(const ArenaDef& a, Vec2 p) {
  double best = 1e300;
  const std::vector<WallSegment> s = all_segments(a);
  for (size_t k = 4; k < s.size(); ++k) best = std::min(best, dist_point_segment(p, s[k].a, s[k].b));
  return best;
}

inline bool inside_box(const ArenaDef& a, Vec2 p) {
  for (const Box& b : a.boxes) {
    if (p.x > b.x0 && p.x < b.x1 && p.y > b.y0 && p.y < b.y1) return true;
  }
  return false;
}

inline std::vector<Motor> random_motors(Rng& rng, int n, double amplitude) {
  std::vector<Motor> m(n);
  for (Motor& x : m) {
    x.left = static_cast<float>(rng.uniform(-amplitude, amplitude));
    x.right = static_cast<float>(rng.uniform(-amplitude, amplitude));
  }
  return m;
}

}  // namespace swarm::world::testing
