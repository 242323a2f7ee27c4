// The world's state at rest: hash, save, restore (idl/world_state.proto).

#include <cmath>
#include <numbers>

#include "world_server/core.h"
#include "world_server/hash.h"
#include "world_server/world.h"
#include "world_state.pb.h"

namespace swarm::world {

namespace detail {

uint64_t hash_core(const Core& c) {
  Fnv1a h;
  h.add(c.tick);
  h.add(c.season);
  for (const Pose& p : c.poses) {
    h.add(p.x);
    h.add(p.y);
    h.add(p.heading);
  }
  for (size_t i = 0; i < c.poses.size(); ++i) {
    h.add(c.collisions[i]);
    h.add(c.eaten_total[i]);
    h.add(c.eaten_last[i]);
  }
  for (const Vec2& p : c.plants) {
    h.add(p.x);
    h.add(p.y);
  }
  for (const Vec2& p : c.patch_centres) {
    h.add(p.x);
    h.add(p.y);
  }
  h.add(c.plant_rng.state());
  h.add(c.pose_rng.state());
  h.add(c.total_eaten);
  h.add(c.total_collisions);
  return h.value();
}

}  // namespace detail

namespace {
constexpr uint32_t kStateVersion = 1;

bool read_rng(const google::protobuf::RepeatedField<uint64_t>& words, Rng::State* out) {
  if (words.size() != static_cast<int>(out->size())) return false;
  for (size_t i = 0; i < out->size(); ++i) (*out)[i] = words[static_cast<int>(i)];
  return true;
}
}  // namespace

void World::save(proto::WorldState* out) const {
  const detail::Core& c = *core_;
  out->Clear();
  out->set_version(kStateVersion);
  out->set_def_hash(def_hash(c.def));
  out->set_tick(c.tick);
  out->set_season(c.season);
  for (size_t i = 0; i < c.poses.size(); ++i) {
    proto::WorldState::Robot* r = out->add_robots();
    r->set_x(c.poses[i].x);
    r->set_y(c.poses[i].y);
    r->set_heading(c.poses[i].heading);
    r->set_collisions(c.collisions[i]);
    r->set_plants_eaten_total(c.eaten_total[i]);
    r->set_plants_eaten_last_step(c.eaten_last[i]);
  }
  for (const Vec2& p : c.plants) {
    proto::WorldState::Point* q = out->add_plants();
    q->set_x(p.x);
    q->set_y(p.y);
  }
  for (const Vec2& p : c.patch_centres) {
    proto::WorldState::Point* q = out->add_patch_centres();
    q->set_x(p.x);
    q->set_y(p.y);
  }
  for (uint64_t w : c.plant_rng.state()) out->add_plant_rng(w);
  for (uint64_t w : c.pose_rng.state()) out->add_pose_rng(w);
  out->set_total_plants_eaten(c.total_eaten);
  out->set_total_collisions(c.total_collisions);
}

std::string World::restore(const proto::WorldState& in) {
  const detail::Core& cur = *core_;
  if (in.version() != kStateVersion) {
    return "WorldState version " + std::to_string(in.version()) + " (expected " +
           std::to_string(kStateVersion) + ")";
  }
  if (in.def_hash() != def_hash(cur.def)) return "WorldState was saved from a different WorldDef";
  if (in.robots_size() != static_cast<int>(cur.poses.size())) {
    return "WorldState has " + std::to_string(in.robots_size()) + " robots, this world " +
           std::to_string(cur.poses.size());
  }
  if (in.patch_centres_size() != static_cast<int>(cur.patch_centres.size())) {
    return "WorldState has the wrong number of patch centres";
  }
  // Which phase of the schedule the saved tick is in, and its season.
  size_t phase = 0;
  while (phase + 1 < cur.def.schedule.size() && cur.def.schedule[phase + 1].start_tick <= in.tick()) ++phase;
  if (in.season() != cur.def.schedule[phase].season) {
    return "WorldState season " + std::to_string(in.season()) + " does not match the schedule at tick " +
           std::to_string(in.tick());
  }

  auto next = std::make_unique<detail::Core>(cur);
  detail::Core& c = *next;
  Rng::State plant_state, pose_state;
  if (!read_rng(in.plant_rng(), &plant_state) || !read_rng(in.pose_rng(), &pose_state)) {
    return "WorldState RNG states must have 4 words each";
  }
  std::vector<Pose> poses;
  for (const proto::WorldState::Robot& r : in.robots()) poses.push_back({r.x(), r.y(), r.heading()});
  for (const Pose& p : poses) {
    if (!(p.heading >= -std::numbers::pi && p.heading < std::numbers::pi)) {
      return "WorldState heading outside [-pi, pi)";
    }
  }
  if (std::string why = detail::check_poses(c, poses); !why.empty()) return "WorldState: " + why;
  c.poses = std::move(poses);
  c.plants.clear();
  for (const proto::WorldState::Point& p : in.plants()) {
    const Vec2 v{p.x(), p.y()};
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !detail::disc_clear_of_walls(c, v, c.def.plants.radius)) {
      return "WorldState: plant " + std::to_string(c.plants.size()) + " overlaps a wall";
    }
    c.plants.push_back(v);
  }
  for (int i = 0; i < in.patch_centres_size(); ++i) {
    c.patch_centres[i] = {in.patch_centres(i).x(), in.patch_centres(i).y()};
  }
  for (int i = 0; i < in.robots_size(); ++i) {
    c.collisions[i] = in.robots(i).collisions();
    c.eaten_total[i] = in.robots(i).plants_eaten_total();
    c.eaten_last[i] = in.robots(i).plants_eaten_last_step();
  }
  c.plant_rng.set_state(plant_state);
  c.pose_rng.set_state(pose_state);
  c.tick = in.tick();
  c.phase = phase;
  c.season = in.season();
  c.fallback_spot[2] = c.patch_centres.front();
  c.total_eaten = in.total_plants_eaten();
  c.total_collisions = in.total_collisions();
  detail::refresh_derived(c);
  core_ = std::move(next);
  return "";
}

}  // namespace swarm::world
