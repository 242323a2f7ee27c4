#include "world_server/world_def.h"

#include <cmath>
#include <sstream>

#include "world_server/geometry.h"
#include "world_server/hash.h"

namespace swarm::world {

ArenaDef default_arena() {
  ArenaDef a;
  // Buildings and rocks (solid boxes), spread over the field.
  a.boxes = {
      {110, 80, 230, 150},  {330, 60, 380, 200},  {520, 90, 690, 140},  {800, 60, 900, 170},
      {90, 300, 170, 450},  {290, 330, 450, 400}, {590, 280, 650, 470}, {760, 330, 940, 400},
  };
  // Thin rock walls ("black lines" of Fig. 1).
  a.walls = {
      {{250, 250}, {480, 250}},
      {{720, 210}, {960, 240}},
      {{480, 440}, {530, 496}},
  };
  return a;
}

int plant_count(const PlantDef& p, int season) {
  switch (season) {
    case 1: return p.count_season1;
    case 2: return p.count_season2;
    default: return p.count_season3;
  }
}

namespace {

bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }
bool inside(const ArenaDef& a, Vec2 p) {
  return p.x >= 0.0 && p.x <= a.width && p.y >= 0.0 && p.y <= a.height;
}

// Free area for a robot centre, estimated on a lattice: what the arena can
// hold, used only to refuse hopelessly crowded defs.
double free_area_for_bodies(const WorldDef& def) {
  const ArenaDef& a = def.arena;
  const double r = def.body.diameter / 2.0;
  const double step = std::max(r / 2.0, std::sqrt(a.width * a.height / 250000.0));
  std::vector<geom::Seg> segs;
  for (const WallSegment& w : a.walls) segs.push_back(geom::make_seg(w.a, w.b, false));
  double count = 0.0;
  for (double y = r + step / 2; y < a.height - r; y += step) {
    for (double x = r + step / 2; x < a.width - r; x += step) {
      bool free = true;
      for (const Box& b : a.boxes) {
        if (x > b.x0 - r && x < b.x1 + r && y > b.y0 - r && y < b.y1 + r) {
          free = false;
          break;
        }
      }
      for (size_t k = 0; free && k < segs.size(); ++k) {
        if (geom::dist2_point_seg({x, y}, segs[k]) < r * r) free = false;
      }
      if (free) count += 1.0;
    }
  }
  return count * step * step;
}

}  // namespace

DefError validate(const WorldDef& def) {
  const ArenaDef& a = def.arena;
  const PlantDef& p = def.plants;
  const auto at = [](const std::string& field, size_t i, const std::string& sub = "") {
    return field + "[" + std::to_string(i) + "]" + sub;
  };
  if (def.robot_count < 1) {
    return {"robot_count", "must be >= 1 (got " + std::to_string(def.robot_count) + ")"};
  }
  if (!finite_positive(a.width)) return {"arena.width", "must be finite and > 0"};
  if (!finite_positive(a.height)) return {"arena.height", "must be finite and > 0"};
  if (DefError e = validate(def.body); !e.ok()) return e.within("body");
  if (!finite_positive(p.radius)) return {"plants.radius", "must be finite and > 0"};
  if (p.count_season1 < 0) return {"plants.count_season1", "must be >= 0"};
  if (p.count_season2 < 0) return {"plants.count_season2", "must be >= 0"};
  if (p.count_season3 < 0) return {"plants.count_season3", "must be >= 0"};
  if (p.patch_count < 1) return {"plants.patch_count", "must be >= 1"};
  if (!finite_positive(p.patch_radius)) return {"plants.patch_radius", "must be finite and > 0"};
  if (!std::isfinite(p.patch_separation) || p.patch_separation < 0.0) {
    return {"plants.patch_separation", "must be finite and >= 0"};
  }
  if (!std::isfinite(p.band_width) || p.band_width <= p.radius) {
    return {"plants.band_width", "must be > plants.radius"};
  }
  if (p.max_draws < 1) return {"plants.max_draws", "must be >= 1"};
  if (!finite_positive(def.grid_cell)) return {"grid_cell", "must be finite and > 0"};
  if ((a.width / def.grid_cell) * (a.height / def.grid_cell) > 1e7) {
    return {"grid_cell", "too small for the arena (> 1e7 cells)"};
  }
  if (def.schedule.empty()) return {"schedule", "must not be empty"};
  if (def.schedule.front().start_tick != 0) return {"schedule", "must start at tick 0"};
  bool uses_season3 = false;
  for (size_t i = 0; i < def.schedule.size(); ++i) {
    const SeasonPhase& ph = def.schedule[i];
    if (ph.season < 1 || ph.season > 3) {
      return {at("schedule", i, ".season"), "must be 1, 2 or 3 (got " + std::to_string(ph.season) + ")"};
    }
    if (i > 0 && ph.start_tick <= def.schedule[i - 1].start_tick) {
      return {at("schedule", i, ".start_tick"), "must increase"};
    }
    uses_season3 |= ph.season == 3;
  }
  for (size_t i = 0; i < a.boxes.size(); ++i) {
    const Box& bx = a.boxes[i];
    if (!(bx.x0 < bx.x1 && bx.y0 < bx.y1) || !inside(a, {bx.x0, bx.y0}) || !inside(a, {bx.x1, bx.y1})) {
      return {at("arena.boxes", i), "must have x0 < x1, y0 < y1 and lie inside the arena"};
    }
  }
  for (size_t i = 0; i < a.walls.size(); ++i) {
    const WallSegment& w = a.walls[i];
    if (w.a == w.b || !inside(a, w.a) || !inside(a, w.b) || !std::isfinite(w.a.x + w.a.y + w.b.x + w.b.y)) {
      return {at("arena.walls", i), "must have two distinct ends inside the arena"};
    }
  }
  if (uses_season3 && a.boxes.empty() && a.walls.empty()) {
    return {"arena", "needs at least one interior wall or box for season 3"};
  }
  // Random sequential placement stalls well before dense packing: ask for
  // four times the square each body occupies.
  const double need = 4.0 * def.robot_count * def.body.diameter * def.body.diameter;
  if (free_area_for_bodies(def) < need) {
    return {"arena", "too small for " + std::to_string(def.robot_count) + " robots"};
  }
  return {};
}

uint64_t def_hash(const WorldDef& def) {
  detail::Fnv1a h;
  h.add(def.seed);
  h.add(def.robot_count);
  h.add(def.arena.width);
  h.add(def.arena.height);
  for (const Box& b : def.arena.boxes) h.add(b);
  for (const WallSegment& w : def.arena.walls) h.add(w);
  const BodyDef& b = def.body;  // field by field: padding bytes are not data
  for (double v : {b.diameter, b.max_speed, b.max_turn_deg, b.proximity_range, b.plant_ray_range,
                   b.smell_range, b.contact_skin}) {
    h.add(v);
  }
  h.add(b.max_draws);
  const PlantDef& p = def.plants;
  h.add(p.radius);
  h.add(p.count_season1);
  h.add(p.count_season2);
  h.add(p.count_season3);
  h.add(p.patch_count);
  h.add(p.patch_radius);
  h.add(p.patch_separation);
  h.add(p.band_width);
  h.add(p.max_draws);
  for (const SeasonPhase& s : def.schedule) {
    h.add(s.start_tick);
    h.add(s.season);
  }
  // Not grid_cell: it changes only the work done, and a checkpoint resumes
  // the same under any cell size.
  return h.value();
}

}  // namespace swarm::world
