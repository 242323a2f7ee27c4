// Phase 2: move and collide. Robots move one after another in index order,
// each against the walls and the *current* positions of the others:
//
//   heading' = wrap(heading + omega)            turning never collides (a disc)
//   d        = v * (cos heading', sin heading')
//   t        = first contact time in [0, 1] of the disc swept along d
//              against every wall (capsule) and every other body (disc)
//   position' = position + t * d                "cut at contact", no sliding
//
// Contact is computed for radius + contact_skin so that the body stops just
// short of touching; the final position is then checked with the exact
// radius and, should rounding ever fail that check, the body stays where it
// was. So no body overlaps a wall, the boundary or another body, whatever the
// motors. A move cut short (t < 1) counts one collision for the mover.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "world_server/core.h"
#include "world_server/trig.h"

namespace swarm::world::detail {

namespace {

// Largest t in [0, 1] for robot i moving from p along d; `reach` bounds how
// far from p anything touched can be (radius + |d| for walls, twice that for
// body centres).
double first_contact(const Core& c, int i, Vec2 p, Vec2 d, double wall_reach, double body_reach,
                     Nearby* near) {
  const double r = c.k.radius;
  double t = 1.0;
  const double wall_rho = r + c.k.skin;
  const double wall_reach2 = wall_reach * wall_reach;
  near->segs.clear();
  near->bodies.clear();
  auto wall = [&](int32_t s) {
    const geom::Seg& seg = c.segs[s];
    if (geom::dist2_point_seg(p, seg) >= wall_reach2) return;  // out of reach this tick
    near->segs.push_back(s);
    t = std::min(t, geom::sweep_point_capsule(p, d, seg, wall_rho));
  };
  const double body_rho = 2.0 * r + c.k.skin;
  const double body_reach2 = body_reach * body_reach;
  auto body = [&](int32_t j) {
    const Vec2 q{c.poses[j].x, c.poses[j].y};
    if (geom::norm2(q - p) >= body_reach2) return;
    near->bodies.push_back(q);
    t = std::min(t, geom::sweep_point_circle(p, d, q, body_rho));
  };
  // Candidates from the last sense's lists when they provably hold every
  // wall and body within reach (Derived::move_from_sense; the mover has not
  // moved since), else from the grid. The filters are the same, so are the
  // walls and bodies kept, and t is a minimum: the same either way.
  if (c.k.move_from_sense) {
    for (int32_t x = c.sensed_wall_start[i]; x < c.sensed_wall_start[i + 1]; ++x) wall(c.sensed_walls[x]);
    for (int32_t x = c.sensed_body_start[i]; x < c.sensed_body_start[i + 1]; ++x) body(c.sensed_bodies[x]);
    return t;
  }
  for (int32_t s : c.grid.segs_near(c.grid.cell_of(p))) wall(s);
  const CellRange cr = c.grid.range(p, body_reach);
  c.grid.for_robot_cells(cr, [&](int cell_id) {
    for (int32_t j = c.grid.robot_head(cell_id); j >= 0; j = c.grid.robot_next(j)) {
      if (j != i) body(j);
    }
  });
  return t;
}

// True if a body at np overlaps nothing (exact radius). np is within |d| of
// p, so *near holds everything it could touch.
bool clear_at(const Core& c, Vec2 np, const Nearby& near) {
  const double r2 = c.k.radius * c.k.radius;
  for (int32_t s : near.segs) {
    if (geom::dist2_point_seg(np, c.segs[s]) < r2) return false;
  }
  const double body2 = 4.0 * r2;
  for (const Vec2& q : near.bodies) {
    if (geom::norm2(q - np) < body2) return false;
  }
  return true;
}

}  // namespace

// Query radii get this much slack over the exact reach, for rounding.
constexpr double kReachSlack = 1e-9;

void move_and_collide(Core& c) {
  constexpr double kPi = std::numbers::pi;
  const int n = static_cast<int>(c.poses.size());
  const double r = c.k.radius;
  std::fill(c.collided.begin(), c.collided.end(), 0);
  for (int i = 0; i < n; ++i) {
    Pose& ps = c.poses[i];
    if (c.turn[i] != 0.0) {
      double h = ps.heading + c.turn[i];
      if (h >= kPi) h -= 2.0 * kPi;
      if (h < -kPi) h += 2.0 * kPi;
      ps.heading = h;
      c.dirs[i] = geom::cos_sin(h);
    }
    const double v = c.speed[i];
    if (v == 0.0) continue;
    const Vec2 p{ps.x, ps.y};
    const Vec2 d = v * c.dirs[i];
    // Anything this move could touch lies within these of p.
    const double wall_reach = r + std::abs(v) + 2.0 * c.k.skin + kReachSlack;
    const double body_reach = 2.0 * r + std::abs(v) + 2.0 * c.k.skin + kReachSlack;
    const double t = first_contact(c, i, p, d, wall_reach, body_reach, &c.near);
    if (t < 1.0) {
      ++c.collisions[i];
      ++c.total_collisions;
      c.collided[i] = 1;
      if (t <= 0.0) continue;
    }
    const Vec2 np = p + t * d;
    if (!clear_at(c, np, c.near)) continue;
    ps.x = np.x;
    ps.y = np.y;
    c.grid.robot_place(i, c.grid.cell_of(np));
  }
}

}  // namespace swarm::world::detail
