#pragma once
// The colour scale of a drawing (view/colour.h's ColourScale) for a run:
// tau over the run's gene space, fitness over a range that only grows, so
// that a video's or a page's colours keep their meaning as it plays.

#include "core/arena_view.h"
#include "view.pb.h"
#include "view/colour.h"

namespace swarm::view {

// `header` may be null (a live swarm: the robots' default tau range).
ColourScale scale_of(const proto::ViewHeader* header, ColourBy by);
// Widens a fitness scale to hold every fitness of `v` (at a round number).
void widen(ColourScale* s, const ArenaView& v);

}  // namespace swarm::view
