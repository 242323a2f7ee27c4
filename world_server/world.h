#pragma once
// The world server's simulation core (docs/design.md, "What runs", "The robot and the world"; paper §3.1-3.2):
// arena, robot bodies, collisions, ray sensors, plants and seasons. Knows no
// transport: the caller hands in every robot's Motor and reads back every
// robot's Sensors and plants eaten, once per tick.
//
//   World w(def);                      // sensors() hold the initial state's
//   for (;;) {
//     w.step(motors);                  // one tick: motors -> move -> eat -> season -> sense
//     use(w.sensors(), w.plants_eaten());
//   }
//
// Same def (seed included) and same motors give bit-identical states.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/body_types.h"
#include "world_server/world_def.h"

namespace swarm::proto {
class WorldState;
}

namespace swarm::world {

namespace detail {
struct Core;
}

class World {
 public:
  // Throws std::invalid_argument with validate(def)'s reason if the def is
  // bad, or if the robots cannot be placed.
  explicit World(const WorldDef& def);
  ~World();
  World(const World& other);
  World& operator=(const World& other);
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  // Advances one tick. motors[i] drives robot i; wheel speeds beyond
  // +-max_speed are clamped, NaN counts as 0. REQUIRES (normally):
  // motors.size() == robot_count(); robots without an entry stand still and
  // extra entries are ignored.
  void step(std::span<const Motor> motors);

  uint64_t tick() const;  // steps done
  int season() const;     // season in force (1, 2 or 3)
  int robot_count() const;
  const WorldDef& def() const;

  // Sensors of the current state, one per robot (layout: core/body_types.h).
  const std::vector<Sensors>& sensors() const;
  // Plants robot i ate during the last step (all 0 before the first).
  const std::vector<int>& plants_eaten() const;

  const std::vector<Pose>& poses() const;
  const std::vector<Vec2>& plants() const;         // plant centres
  const std::vector<Vec2>& patch_centres() const;  // season 2's patches
  const std::vector<uint64_t>& collisions() const;           // per robot, since start
  // Whether robot i collided in the last step (false before the first, and
  // right after a restore).
  bool collided(size_t i) const;
  // The wheel speeds the last step applied to robot i (clamped, and the
  // turn limit taken back into them); 0 before the first step.
  Motor applied_wheels(size_t i) const;
  const std::vector<uint64_t>& plants_eaten_total() const;   // per robot, since start
  uint64_t total_plants_eaten() const;
  uint64_t total_collisions() const;

  // FNV-1a over the full state: tick, season, poses, plants, patch centres,
  // RNG states and counters.
  uint64_t state_hash() const;

  void save(proto::WorldState* out) const;
  // "" on success (the world then continues exactly as the saved one would),
  // else the reason, and the world is unchanged.
  std::string restore(const proto::WorldState& in);

  // Placement, for tests and scripted scenarios. Each returns "" or a reason
  // (and then changes nothing), and recomputes the sensors.
  // REQUIRES for success: one pose per robot, inside the arena, overlapping
  // no wall and no other robot. Headings are wrapped to [-pi, pi).
  std::string set_poses(std::span<const Pose> poses);
  // Replaces all plants (any count; it then stays constant until the next
  // season switch). REQUIRES for success: every plant disc clear of walls.
  // Plants under a robot are eaten at the next step.
  std::string set_plants(std::span<const Vec2> plants);

 private:
  std::unique_ptr<detail::Core> core_;
};

}  // namespace swarm::world
