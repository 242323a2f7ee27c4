// Seasons and their plant distributions (paper §3.1, Fig. 2). Every draw
// comes from the plant stream, so robots' behaviour never shifts where the
// plants of another run appear -- except through which plants get eaten.
//
//   season 1: uniform over the free space;
//   season 2: uniform over discs of patch_radius around patch_count centres
//             (the centres are drawn once per run), a patch chosen uniformly;
//   season 3: uniform over the band of width band_width around interior
//             walls and boxes (never along the virtual boundary wall).
// Every plant keeps its whole disc out of walls and off robots (a plant never
// appears under a body: it would be eaten without being found).

#include <cmath>
#include <numbers>

#include "world_server/core.h"
#include "world_server/trig.h"

namespace swarm::world::detail {

bool in_wall_band(const Core& c, Vec2 p) {
  const double band2 = c.def.plants.band_width * c.def.plants.band_width;
  for (int32_t s : c.grid.segs_near(c.grid.cell_of(p))) {
    const geom::Seg& seg = c.segs[s];
    if (!seg.boundary && geom::dist2_point_seg(p, seg) <= band2) return true;
  }
  return false;
}

Vec2 draw_plant(Core& c, int season) {
  const PlantDef& pd = c.def.plants;
  const double w = c.def.arena.width, h = c.def.arena.height;
  // First try to keep off robots; if the space is that crowded, settle for
  // walls only (the plant is then eaten at once, which is what a crowd does).
  for (int draw = 0; draw < 2 * pd.max_draws; ++draw) {
    Vec2 q;
    if (season == 2) {
      const Vec2 centre = c.patch_centres[c.plant_rng.below(static_cast<uint32_t>(c.patch_centres.size()))];
      const double rr = pd.patch_radius * std::sqrt(c.plant_rng.uniform());
      const double a = c.plant_rng.uniform(0.0, 2.0 * std::numbers::pi);
      const Vec2 dir = geom::cos_sin(a);
      q = {centre.x + rr * dir.x, centre.y + rr * dir.y};
    } else {
      q = {c.plant_rng.uniform(0.0, w), c.plant_rng.uniform(0.0, h)};
    }
    if (!disc_clear_of_walls(c, q, pd.radius)) continue;
    if (season == 3 && !in_wall_band(c, q)) continue;
    if (draw < pd.max_draws && !disc_clear_of_robots(c, q, pd.radius, -1)) continue;
    return q;
  }
  return c.fallback_spot[season];
}

void redraw_plants(Core& c, int season) {
  const int n = plant_count(c.def.plants, season);
  c.plants.assign(n, Vec2{});
  c.grid.clear_plants(n);
  c.smell_clear.clear();  // every plant moved: no robot's bound holds
  c.respawned.clear();    // indices of plants that may no longer exist
  for (int i = 0; i < n; ++i) {
    c.plants[i] = draw_plant(c, season);
    c.grid.plant_place(i, c.grid.cell_of(c.plants[i]));
  }
}

// Phase 4: the season schedule, applied by tick after the eat phase, so a
// switch redraws the plants before the sense phase sees them.
void apply_season(Core& c) {
  const std::vector<SeasonPhase>& sched = c.def.schedule;
  while (c.phase + 1 < sched.size() && sched[c.phase + 1].start_tick <= c.tick) ++c.phase;
  const int s = sched[c.phase].season;
  if (s != c.season) {
    c.season = s;
    redraw_plants(c, s);
  }
}

}  // namespace swarm::world::detail
