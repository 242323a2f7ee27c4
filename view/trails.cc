#include "view/trails.h"

namespace swarm::view {

void Trails::add(const ArenaView& v) {
  if (v.bodies.size() != paths_.size() || (!paths_.empty() && v.tick < last_tick_)) {
    paths_.assign(v.bodies.size(), {});
  }
  last_tick_ = v.tick;
  const uint64_t oldest = v.tick > window_ ? v.tick - window_ : 0;
  for (size_t i = 0; i < paths_.size(); ++i) {
    auto& p = paths_[i];
    if (p.empty() || p.back().tick != v.tick) p.push_back({v.bodies[i].x, v.bodies[i].y, v.tick});
    while (!p.empty() && p.front().tick < oldest) p.pop_front();
  }
}

}  // namespace swarm::view
