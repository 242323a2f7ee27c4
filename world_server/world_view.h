#pragma once
// The world as a watcher sees it (core/arena_view.h): its shape from the
// def, and at a tick the robots' bodies and the plants. Pure: the world
// server publishes it (world_server/world_process.h), the one-process run
// writes it into its view file.

#include "core/arena_view.h"
#include "world_server/world.h"
#include "world_server/world_def.h"

namespace swarm::world {

ArenaShape arena_shape(const WorldDef& def);

// The view of `w` now: tick, season, bodies, plants, and the shape when
// `with_shape`. minds stays empty (the robots' part).
ArenaView arena_view(const World& w, bool with_shape);

}  // namespace swarm::world
