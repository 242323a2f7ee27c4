// Where bodies and plants may be: the free-space tests every placement uses,
// and building the world's initial state.

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "world_server/core.h"
#include "world_server/trig.h"

namespace swarm::world::detail {

bool disc_clear_of_walls(const Core& c, Vec2 p, double r) {
  const ArenaDef& a = c.def.arena;
  if (!(p.x >= r && p.x <= a.width - r && p.y >= r && p.y <= a.height - r)) return false;
  const int cell = c.grid.cell_of(p);
  const double r2 = r * r;
  for (int32_t s : c.grid.segs_near(cell)) {
    if (geom::dist2_point_seg(p, c.segs[s]) < r2) return false;
  }
  for (int32_t b : c.grid.boxes_near(cell)) {
    const Box& bx = a.boxes[b];
    if (p.x > bx.x0 && p.x < bx.x1 && p.y > bx.y0 && p.y < bx.y1) return false;
  }
  return true;
}

bool disc_clear_of_robots(const Core& c, Vec2 p, double r, int ignore) {
  const double reach = r + c.k.radius;
  const double reach2 = reach * reach;
  const CellRange cr = c.grid.range(p, reach);
  for (int cy = cr.cy0; cy <= cr.cy1; ++cy) {
    for (int cx = cr.cx0; cx <= cr.cx1; ++cx) {
      for (int32_t j = c.grid.robot_head(cy * c.grid.cols() + cx); j >= 0; j = c.grid.robot_next(j)) {
        if (j == ignore) continue;
        const Pose& q = c.poses[j];
        if (geom::norm2(Vec2{q.x - p.x, q.y - p.y}) < reach2) return false;
      }
    }
  }
  return true;
}

std::string check_poses(const Core& c, std::span<const Pose> poses) {
  if (poses.size() != c.poses.size()) {
    return "expected " + std::to_string(c.poses.size()) + " poses, got " + std::to_string(poses.size());
  }
  const double r = c.k.radius;
  for (size_t i = 0; i < poses.size(); ++i) {
    const Pose& p = poses[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.heading)) {
      return "pose " + std::to_string(i) + " is not finite";
    }
    if (!disc_clear_of_walls(c, {p.x, p.y}, r)) {
      return "robot " + std::to_string(i) + " overlaps a wall or leaves the arena";
    }
    for (size_t j = 0; j < i; ++j) {
      const double dx = p.x - poses[j].x, dy = p.y - poses[j].y;
      if (dx * dx + dy * dy < 4.0 * r * r) {
        return "robots " + std::to_string(j) + " and " + std::to_string(i) + " overlap";
      }
    }
  }
  return "";
}

void refresh_derived(Core& c) {
  const int n = static_cast<int>(c.poses.size());
  c.dirs.resize(n);
  c.grid.clear_robots(n);
  for (int i = 0; i < n; ++i) {
    const Pose& p = c.poses[i];
    c.dirs[i] = geom::cos_sin(p.heading);  // the same function as the move phase
    c.grid.robot_place(i, c.grid.cell_of({p.x, p.y}));
  }
  const int m = static_cast<int>(c.plants.size());
  c.grid.clear_plants(m);
  for (int i = 0; i < m; ++i) c.grid.plant_place(i, c.grid.cell_of(c.plants[i]));
  c.smell_clear.clear();  // plants and poses may all have changed
  c.respawned.clear();    // indices of plants that may no longer exist
  sense(c);
}

namespace {

Derived derive(const WorldDef& def) {
  Derived k;
  const BodyDef& b = def.body;
  k.radius = b.diameter / 2.0;
  k.max_turn_rad = b.max_turn_deg * std::numbers::pi / 180.0;
  k.skin = b.contact_skin;
  k.prox_reach = k.radius + b.proximity_range;
  k.plant_reach = k.radius + b.plant_ray_range;
  k.smell_reach = k.radius + b.smell_range;
  const double eat = k.radius + def.plants.radius;
  k.eat_dist2 = eat * eat;
  // A cell's wall list must answer, for any point inside the cell: the
  // sweep of one move, a proximity ray, and the plant/body placement tests.
  k.wall_margin = std::max({k.radius + b.max_speed + 2.0 * k.skin, k.prox_reach, def.plants.radius,
                            def.plants.band_width, k.radius + k.skin});
  // A body the mover could touch is within 2r + max_speed + 2 skin of it
  // now, and so, having moved at most max_speed since, within 2r + 2
  // max_speed + 2 skin of it at the last sense, where the proximity rays
  // took every body within 2r + proximity_range (walls: r + max_speed + 2
  // skin against r + proximity_range). 1e-6 covers rounding.
  k.move_from_sense = 2.0 * b.max_speed + 2.0 * k.skin + 1e-6 < b.proximity_range;
  return k;
}

std::vector<geom::Seg> build_segments(const ArenaDef& a) {
  std::vector<geom::Seg> s;
  const Vec2 c00{0, 0}, c10{a.width, 0}, c11{a.width, a.height}, c01{0, a.height};
  s.push_back(geom::make_seg(c00, c10, true));
  s.push_back(geom::make_seg(c10, c11, true));
  s.push_back(geom::make_seg(c11, c01, true));
  s.push_back(geom::make_seg(c01, c00, true));
  for (const Box& b : a.boxes) {
    const Vec2 p00{b.x0, b.y0}, p10{b.x1, b.y0}, p11{b.x1, b.y1}, p01{b.x0, b.y1};
    s.push_back(geom::make_seg(p00, p10, false));
    s.push_back(geom::make_seg(p10, p11, false));
    s.push_back(geom::make_seg(p11, p01, false));
    s.push_back(geom::make_seg(p01, p00, false));
  }
  for (const WallSegment& w : a.walls) s.push_back(geom::make_seg(w.a, w.b, false));
  return s;
}

// The first lattice point (step: plant radius) where a plant of the season
// may stand; used only if rejection sampling ever gives up.
bool scan_spot(const Core& c, int season, Vec2* out) {
  const double r = c.def.plants.radius;
  for (double y = r; y <= c.def.arena.height - r; y += r) {
    for (double x = r; x <= c.def.arena.width - r; x += r) {
      const Vec2 p{x, y};
      if (disc_clear_of_walls(c, p, r) && (season != 3 || in_wall_band(c, p))) {
        *out = p;
        return true;
      }
    }
  }
  return false;
}

}  // namespace

void init_core(Core& c, const WorldDef& def) {
  c.def = def;
  c.k = derive(def);
  c.segs = build_segments(def.arena);
  const int n = def.robot_count;
  c.grid.build(def.arena, def.grid_cell, c.segs, c.k.wall_margin, n, 0);
  c.plant_rng = Rng(def.seed, Rng::kPlantStream);
  c.pose_rng = Rng(def.seed, Rng::kPoseStream);

  // Initial poses: uniform free positions, no overlap, uniform headings.
  const double r = c.k.radius;
  const double clear = r + c.k.skin;
  c.poses.assign(n, Pose{});
  for (int i = 0; i < n; ++i) {
    bool placed = false;
    for (int draw = 0; draw < def.body.max_draws && !placed; ++draw) {
      const Vec2 p{c.pose_rng.uniform(clear, def.arena.width - clear),
                   c.pose_rng.uniform(clear, def.arena.height - clear)};
      if (disc_clear_of_walls(c, p, clear) && disc_clear_of_robots(c, p, r + 2.0 * c.k.skin, -1)) {
        c.poses[i] = {p.x, p.y, c.pose_rng.uniform(-std::numbers::pi, std::numbers::pi)};
        c.grid.robot_place(i, c.grid.cell_of(p));
        placed = true;
      }
    }
    if (!placed) {
      throw std::invalid_argument("could not place robot " + std::to_string(i) + " after " +
                                  std::to_string(def.body.max_draws) + " draws: arena too crowded");
    }
  }
  c.speed.assign(n, 0.0);
  c.turn.assign(n, 0.0);
  c.collisions.assign(n, 0);
  c.collided.assign(n, 0);
  c.eaten_total.assign(n, 0);
  c.eaten_last.assign(n, 0);
  c.total_eaten = c.total_collisions = 0;
  c.tick = 0;
  c.phase = 0;
  c.season = def.schedule.front().season;

  for (int s = 1; s <= 3; ++s) {
    bool used = false;
    for (const SeasonPhase& ph : def.schedule) used |= ph.season == s;
    if (!scan_spot(c, s, &c.fallback_spot[s]) && used) {
      throw std::invalid_argument("season " + std::to_string(s) + " has no free spot for a plant");
    }
  }
  // Patch centres: drawn once per run, before any plant, from the plant
  // stream (so they do not depend on the schedule).
  c.patch_centres.assign(def.plants.patch_count, c.fallback_spot[1]);
  const double sep2 = def.plants.patch_separation * def.plants.patch_separation;
  for (size_t k = 0; k < c.patch_centres.size(); ++k) {
    Vec2 last_free = c.fallback_spot[1];
    bool placed = false;
    for (int draw = 0; draw < def.plants.max_draws && !placed; ++draw) {
      const Vec2 p{c.plant_rng.uniform(0.0, def.arena.width), c.plant_rng.uniform(0.0, def.arena.height)};
      if (!disc_clear_of_walls(c, p, def.plants.radius)) continue;
      last_free = p;
      placed = true;
      for (size_t j = 0; j < k && placed; ++j) placed = geom::norm2(p - c.patch_centres[j]) >= sep2;
    }
    c.patch_centres[k] = last_free;  // separated if placed, else merely free
  }
  c.fallback_spot[2] = c.patch_centres.front();
  redraw_plants(c, c.season);
  refresh_derived(c);
}

}  // namespace swarm::world::detail
