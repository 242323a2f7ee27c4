#pragma once
// The world's state and the phases of one tick, as plain data and free
// functions (one file per phase). world.cc only orchestrates.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/body_types.h"
#include "core/rng.h"
#include "world_server/geometry.h"
#include "world_server/grid.h"
#include "world_server/world_def.h"

namespace swarm::world::detail {

// Numbers derived once from the def, so the step never recomputes them.
struct Derived {
  double radius = 0;          // body radius
  double max_turn_rad = 0;
  double skin = 0;
  double prox_reach = 0;      // ray length from the centre: radius + range
  double plant_reach = 0;
  double smell_reach = 0;
  double eat_dist2 = 0;       // (radius + plant radius)^2
  double wall_margin = 0;     // how far from a cell its wall list reaches
  // The move phase may take its candidates from the last sense's lists (see
  // Core::sensed_walls): true when one move of the mover plus one of any
  // other body stays well inside the proximity reach.
  bool move_from_sense = false;
};

// Walls and bodies that one move could touch, gathered once and used twice
// (sweep, then the exact check at the end point).
struct Nearby {
  std::vector<int32_t> segs;
  std::vector<Vec2> bodies;
};

struct Core {
  WorldDef def;
  Derived k;
  std::vector<geom::Seg> segs;  // 4 boundary walls, then box edges, then thin walls
  Grid grid;

  uint64_t tick = 0;
  size_t phase = 0;  // index into def.schedule in force
  int season = 1;

  std::vector<Pose> poses;
  std::vector<Vec2> dirs;     // (cos, sin) of each heading
  std::vector<double> speed;  // this tick's commands, set by apply_motors
  std::vector<double> turn;
  std::vector<Vec2> plants;
  std::vector<Vec2> patch_centres;
  std::array<Vec2, 4> fallback_spot{};  // per season: a free spot found by scan

  Rng plant_rng;
  Rng pose_rng;

  std::vector<uint64_t> collisions;
  std::vector<uint8_t> collided;  // in the last step; derived, neither hashed nor saved
  std::vector<uint64_t> eaten_total;
  std::vector<int> eaten_last;
  uint64_t total_eaten = 0;
  uint64_t total_collisions = 0;

  std::vector<Sensors> sensors;
  std::vector<int32_t> scratch;  // eat phase: plants one robot eats
  Nearby near;                   // move phase: what the mover could touch
  // Sense phase: each robot's nearest plant last tick. Speeds the search up,
  // never changes its result, so it is neither hashed nor saved.
  std::vector<int32_t> smell_hint;
  // Sense phase: where each robot's last full smell search was made, and a
  // lower bound on the distance from there to every plant except its hint
  // (0: no bound, search). Lowered as plants are redrawn, cleared when the
  // plants are replaced (redraw_plants, refresh_derived). Speeds the search
  // up, never changes its result: derived, neither hashed nor saved.
  std::vector<Vec2> smell_from;
  std::vector<double> smell_clear;
  // What the last sense saw, for the eat phase's shortcut (phase_eat.cc):
  // each robot's position then and the squared distance to its nearest
  // plant (capped at the smell reach squared). Derived: neither hashed nor
  // saved; every path that sets a state ends with sense().
  std::vector<Vec2> sensed_at;
  std::vector<double> sensed_plant_d2;
  std::vector<int32_t> respawned;  // eat phase: plants redrawn so far this tick
  // The walls (segment ids) and bodies (robot ids) each robot's proximity
  // rays considered at the last sense, robot i's in [start[i], start[i+1]).
  // Until a robot moves, everything its next move could touch is among them
  // (phase_move.cc), so the move phase walks no grid. Derived, like the above.
  std::vector<int32_t> sensed_wall_start, sensed_walls;
  std::vector<int32_t> sensed_body_start, sensed_bodies;
};

// Builds everything from the def (validated by the caller): walls, grid,
// initial poses, patch centres, plants, sensors. Throws std::invalid_argument
// if robots or plants cannot be placed.
void init_core(Core& c, const WorldDef& def);

// --- the tick (paper §3.1-3.2), in order ---
void apply_motors(Core& c, std::span<const Motor> motors);  // phase_motors.cc
void move_and_collide(Core& c);                             // phase_move.cc
void eat_and_respawn(Core& c);                              // phase_eat.cc
void apply_season(Core& c);                                 // plants.cc
void sense(Core& c);                                        // phase_sense.cc

// --- placement (placement.cc, plants.cc) ---
// A disc of radius r at p overlaps no wall, box or the boundary.
bool disc_clear_of_walls(const Core& c, Vec2 p, double r);
// ... and overlaps no robot other than `ignore` (-1: none).
bool disc_clear_of_robots(const Core& c, Vec2 p, double r, int ignore);
// The plant centre p lies within the season-3 band of an interior wall.
bool in_wall_band(const Core& c, Vec2 p);
// One plant from the season's distribution, drawn from c.plant_rng.
Vec2 draw_plant(Core& c, int season);
// Replaces every plant by a fresh draw of the season (count of the season).
void redraw_plants(Core& c, int season);
// Re-derives dirs, grid lists and sensors after poses/plants changed.
void refresh_derived(Core& c);
// "" if the poses are inside the arena and overlap no wall or each other.
std::string check_poses(const Core& c, std::span<const Pose> poses);

uint64_t hash_core(const Core& c);

}  // namespace swarm::world::detail
