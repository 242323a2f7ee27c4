#include "world_server/world.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "world_server/core.h"

namespace swarm::world {

World::World(const WorldDef& def) : core_(std::make_unique<detail::Core>()) {
  const std::string why = to_string(validate(def));
  if (!why.empty()) throw std::invalid_argument("WorldDef: " + why);
  detail::init_core(*core_, def);
}

World::~World() = default;
World::World(const World& other) : core_(std::make_unique<detail::Core>(*other.core_)) {}
World& World::operator=(const World& other) {
  if (this != &other) core_ = std::make_unique<detail::Core>(*other.core_);
  return *this;
}
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

// One tick (paper §3.1-3.2). Each phase is a function of its own file.
void World::step(std::span<const Motor> motors) {
  detail::Core& c = *core_;
  detail::apply_motors(c, motors);  // phase_motors.cc: clamp, differential drive
  detail::move_and_collide(c);      // phase_move.cc:   turn, sweep, cut at contact
  detail::eat_and_respawn(c);       // phase_eat.cc:    overlap -> eat -> redraw
  ++c.tick;
  detail::apply_season(c);          // plants.cc:       schedule by tick
  detail::sense(c);                 // phase_sense.cc:  11 values per robot
}

uint64_t World::tick() const { return core_->tick; }
int World::season() const { return core_->season; }
int World::robot_count() const { return static_cast<int>(core_->poses.size()); }
const WorldDef& World::def() const { return core_->def; }
const std::vector<Sensors>& World::sensors() const { return core_->sensors; }
const std::vector<int>& World::plants_eaten() const { return core_->eaten_last; }
const std::vector<Pose>& World::poses() const { return core_->poses; }
const std::vector<Vec2>& World::plants() const { return core_->plants; }
const std::vector<Vec2>& World::patch_centres() const { return core_->patch_centres; }
const std::vector<uint64_t>& World::collisions() const { return core_->collisions; }
bool World::collided(size_t i) const { return i < core_->collided.size() && core_->collided[i] != 0; }
Motor World::applied_wheels(size_t i) const {
  const double half = 0.5 * core_->turn[i] * core_->def.body.diameter;
  return {static_cast<float>(core_->speed[i] - half), static_cast<float>(core_->speed[i] + half)};
}
const std::vector<uint64_t>& World::plants_eaten_total() const { return core_->eaten_total; }
uint64_t World::total_plants_eaten() const { return core_->total_eaten; }
uint64_t World::total_collisions() const { return core_->total_collisions; }
uint64_t World::state_hash() const { return detail::hash_core(*core_); }

std::string World::set_poses(std::span<const Pose> poses) {
  std::vector<Pose> wrapped(poses.begin(), poses.end());
  for (Pose& p : wrapped) {
    if (!std::isfinite(p.heading)) continue;  // refused below
    p.heading = std::remainder(p.heading, 2.0 * std::numbers::pi);  // [-pi, pi]
    if (p.heading >= std::numbers::pi) p.heading -= 2.0 * std::numbers::pi;
  }
  std::string why = detail::check_poses(*core_, wrapped);
  if (!why.empty()) return why;
  core_->poses = std::move(wrapped);
  detail::refresh_derived(*core_);
  return "";
}

std::string World::set_plants(std::span<const Vec2> plants) {
  for (size_t i = 0; i < plants.size(); ++i) {
    if (!std::isfinite(plants[i].x) || !std::isfinite(plants[i].y) ||
        !detail::disc_clear_of_walls(*core_, plants[i], core_->def.plants.radius)) {
      return "plant " + std::to_string(i) + " overlaps a wall or leaves the arena";
    }
  }
  core_->plants.assign(plants.begin(), plants.end());
  detail::refresh_derived(*core_);
  return "";
}

}  // namespace swarm::world
