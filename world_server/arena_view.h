#pragma once
// The world as a watcher sees it (core/arena_view.h): its shape from the
// def, and at a tick the robots' bodies and the plants. The maker remembers
// each robot's collisions at its previous view, so that a view says who
// collided since the one before. Pure: the world server publishes what it
// makes (world_server/world_process.h), the one-process run writes it.

#include <cstdint>
#include <vector>

#include "core/arena_view.h"
#include "world_server/world.h"
#include "world_server/world_def.h"

namespace swarm::world {

ArenaShape arena_shape(const WorldDef& def);

class ViewMaker {
 public:
  // The view of `w` now: tick, season, bodies, plants, and the shape when
  // `with_shape`. minds stays empty (the robots' part).
  ArenaView make(const World& w, bool with_shape);

 private:
  std::vector<uint64_t> collisions_;  // at the previous view
};

}  // namespace swarm::world
