#pragma once
// What a robot's sensors see, recomputed from a view for its drawing: where
// each proximity and plant ray stops and which plant its smell measures
// (world_server/phase_sense.cc's rules, with the world's own ray geometry:
// proximity rays stop at walls, boxes and other bodies, plant rays at the
// first plant disc, smell is the nearest plant centre within range).

#include <array>
#include <cstddef>

#include "core/arena_view.h"
#include "core/body_types.h"

namespace swarm::view {

struct Sight {
  // Distance from the centre along each ray (kRayAnglesDeg) to what it hit,
  // or to the end of its reach.
  std::array<double, kRayCount> proximity{}, plant{};
  int smelled_plant = -1;  // the nearest plant within smell reach, or -1
};

// REQUIRES: robot < v.bodies.size().
Sight sight_of(const ArenaView& v, size_t robot);

// Distance from (x, y) to the nearest interior wall or box edge (not the
// boundary); infinity in an arena without any.
double interior_wall_distance(const ArenaShape& s, double x, double y);

}  // namespace swarm::view
