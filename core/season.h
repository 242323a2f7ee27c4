#pragma once
// A scenario's seasons in succession (docs/design.md, "The robot and the world"): from start_tick on,
// the world lays out plants as `season` (1, 2 or 3) says. The world steps
// through them; the monitor splits its results by them.

#include <cstdint>

namespace swarm {

struct SeasonPhase {
  uint64_t start_tick = 0;
  int season = 1;
};

}  // namespace swarm
