#pragma once
// Every number of the world in one place (Box2D's b2WorldDef habit): the step
// code reads these fields and nothing else. Defaults are docs/design.md, "Defaults for what the paper leaves open".
//
// Units: one world unit is about a ninth of a robot diameter; time is in
// ticks. Coordinates: x to the right in [0, width], y in [0, height], angles
// in radians counter-clockwise from +x (degrees only in the Def fields).

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "core/body_def.h"
#include "core/def_error.h"
#include "core/season.h"

namespace swarm::world {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Vec2&, const Vec2&) = default;
};

// Where a robot is: centre and heading (radians, counter-clockwise from +x,
// kept in [-pi, pi)).
struct Pose {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;
  friend bool operator==(const Pose&, const Pose&) = default;
};

// A solid axis-aligned box (a building, a rock): robots and plants stay out
// of its inside, rays stop at its edges. REQUIRES: x0 < x1, y0 < y1.
struct Box {
  double x0 = 0.0;
  double y0 = 0.0;
  double x1 = 0.0;
  double y1 = 0.0;
};

// A thin wall between two points (zero thickness; bodies keep their radius
// from it). REQUIRES: a != b.
struct WallSegment {
  Vec2 a;
  Vec2 b;
};

// The foraging field (paper §3.1): a rectangle with a virtual boundary wall
// plus interior obstacles given as data.
struct ArenaDef {
  double width = 1024.0;
  double height = 536.0;
  std::vector<Box> boxes;
  std::vector<WallSegment> walls;
};

// A layout in the spirit of the paper's Fig. 1: buildings and rock walls
// spread over the field, free corridors (>= 40 units) between them, and
// every obstacle at least 40 units from the boundary.
ArenaDef default_arena();

// Plants and the three seasons' distributions (paper §3.1, Fig. 2).
struct PlantDef {
  double radius = 4.0;
  int count_season1 = 50;   // uniform over free space
  int count_season2 = 150;  // dense patches
  int count_season3 = 150;  // near interior walls
  // Season 2: patch_count centres drawn once per run, each plant uniform
  // over the disc of patch_radius around a uniformly chosen centre. Centres
  // are at least patch_separation apart so that the patches spread over the
  // field (a centre that finds no such spot in max_draws draws gives it up).
  int patch_count = 6;
  double patch_radius = 32.0;
  double patch_separation = 128.0;
  // Season 3: plant centres within band_width of an interior wall or box.
  double band_width = 18.0;
  // Rejection sampling of one plant tries max_draws draws off robots, then
  // max_draws more ignoring robots (walls are always respected), then falls
  // back to a free spot found by a lattice scan at construction.
  int max_draws = 100000;
  // The most plants the arena holds in any season: no robot eats more in
  // one tick (frames saying otherwise are forged), nor more than tau times
  // that in an evaluation.
  int most() const { return std::max({count_season1, count_season2, count_season3, 1}); }
};

struct WorldDef {
  uint64_t seed = 1;
  int robot_count = 50;
  ArenaDef arena = default_arena();
  BodyDef body;
  PlantDef plants;
  // Sorted by start_tick, the first at tick 0. A scenario of three seasons in
  // succession is three phases (docs/design.md, "The robot and the world").
  std::vector<SeasonPhase> schedule = {{0, 1}};
  // Side of the uniform grid that spatial queries use. Performance only:
  // results do not depend on it (WorldPropertyTest), so def_hash leaves it
  // out. 20 against 32: the default run 1.9% faster, seasons 2 and 3 2%;
  // 16 was slower than 32, 24 and 28 between (2026-12-22, docs/world.md).
  double grid_cell = 20.0;
};

// "" if the def can be built, else a reason a person can act on.
DefError validate(const WorldDef& def);

// How many plants season s holds. REQUIRES: s in {1, 2, 3}.
int plant_count(const PlantDef& plants, int season);

// FNV-1a over every number of the def: a saved state remembers the def it
// came from so that restoring it into another world is refused.
uint64_t def_hash(const WorldDef& def);

}  // namespace swarm::world
