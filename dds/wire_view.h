#pragma once
// ArenaView <-> swarm_dds_ArenaView (topic swarm_view, world -> watchers:
// swarm_view, swarm_inspect). The robots' minds do not travel here (their
// stats carry them): a decoded view has none.

#include <array>
#include <string>
#include <vector>

#include "core/arena_view.h"
#include "swarm_dds.h"

namespace swarm::dds {

// The encoder fills `msg`, whose sequences point into the vectors beside it.
struct WireView {
  swarm_dds_ArenaView msg{};
  std::vector<swarm_dds_ViewBody> bodies;
  std::vector<float> boxes, walls, plants;
};
void to_wire(const ArenaView& v, WireView* out);
// The most plants a view may hold (a season holds at most 150 by default).
inline constexpr uint32_t kMaxViewPlants = 100'000;
// Refuses a view with more bodies than `robots`, a season outside 1-3, a
// number that is not finite, boxes, walls or plants whose lengths do not
// make whole ones, more than kMaxViewPlants plants, or an arena without a
// positive size.
std::string from_wire(const swarm_dds_ArenaView& in, uint32_t robots, ArenaView* out);

}  // namespace swarm::dds
