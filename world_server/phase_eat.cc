// Phase 3: eat and respawn (paper §3.1). In index order, each robot eats
// every plant its body overlaps (centre distance < body radius + plant
// radius); each eaten plant is at once replaced by a fresh draw from the
// current season, so the count stays constant. A plant under two bodies goes
// to the lower index. A robot's plants are respawned in plant-index order
// (not grid-list order) so the plant stream is consumed the same way after a
// restore, whatever order the grid lists were rebuilt in.

#include <algorithm>
#include <cmath>

#include "world_server/core.h"

namespace swarm::world::detail {

namespace {

// Rounding allowance of the shortcut's distance bound (distances here are
// below 10^4, their rounding errors below 10^-11).
constexpr double kBoundSlack = 1e-6;

}  // namespace

void eat_and_respawn(Core& c) {
  const int n = static_cast<int>(c.poses.size());
  const double reach = c.k.radius + c.def.plants.radius;
  c.respawned.clear();
  for (int i = 0; i < n; ++i) {
    const Vec2 p{c.poses[i].x, c.poses[i].y};
    c.scratch.clear();
    // Shortcut: at the last sense every plant was at least sqrt(d2) from
    // where the robot was then, and it has moved `moved` since; if that
    // leaves every plant still standing from then out of reach, only the
    // plants redrawn earlier in this phase can be under the body. Most
    // robots most ticks take it, skipping the grid walk; the plants found
    // are the same either way (then sorted).
    const double moved = std::sqrt(geom::norm2(p - c.sensed_at[i]));
    if (std::sqrt(c.sensed_plant_d2[i]) - moved > reach + kBoundSlack) {
      for (int32_t k : c.respawned) {
        if (geom::norm2(c.plants[k] - p) < c.k.eat_dist2) c.scratch.push_back(k);
      }
    } else {
      const CellRange cr = c.grid.range(p, reach);
      c.grid.for_plant_cells(cr, [&](int cell) {
        for (int32_t k = c.grid.plant_head(cell); k >= 0; k = c.grid.plant_next(k)) {
          if (geom::norm2(c.plants[k] - p) < c.k.eat_dist2) c.scratch.push_back(k);
        }
      });
    }
    c.eaten_last[i] = static_cast<int>(c.scratch.size());
    if (c.scratch.empty()) continue;
    std::sort(c.scratch.begin(), c.scratch.end());
    for (int32_t k : c.scratch) {
      c.plants[k] = draw_plant(c, c.season);
      c.grid.plant_place(k, c.grid.cell_of(c.plants[k]));
      if (std::find(c.respawned.begin(), c.respawned.end(), k) == c.respawned.end()) {
        c.respawned.push_back(k);
      }
    }
    c.eaten_total[i] += c.scratch.size();
    c.total_eaten += c.scratch.size();
  }
}

}  // namespace swarm::world::detail
