#include "dds/wire_view.h"

#include <cmath>

#include "dds/wire_sequence.h"

namespace swarm::dds {
namespace {

template <class Seq>
bool finite(const Seq& s) {
  for (uint32_t i = 0; i < s._length; ++i) {
    if (!std::isfinite(s._buffer[i])) return false;
  }
  return true;
}

template <size_t N, class Seq>
std::vector<std::array<float, N>> groups_of(const Seq& s) {
  std::vector<std::array<float, N>> out(s._length / N);
  for (uint32_t i = 0; i < s._length; ++i) out[i / N][i % N] = s._buffer[i];
  return out;
}

template <size_t N>
void flatten(const std::vector<std::array<float, N>>& in, std::vector<float>* out) {
  out->clear();
  for (const auto& a : in) out->insert(out->end(), a.begin(), a.end());
}

}  // namespace

void to_wire(const ArenaView& v, WireView* out) {
  out->msg.tick = v.tick;
  out->msg.season = v.season;
  const ArenaShape& s = v.shape;
  swarm_dds_ViewShape& w = out->msg.shape;
  w.width = s.width;
  w.height = s.height;
  flatten(s.boxes, &out->boxes);
  flatten(s.walls, &out->walls);
  detail::point(w.boxes, out->boxes);
  detail::point(w.walls, out->walls);
  w.robot_diameter = s.robot_diameter;
  w.plant_radius = s.plant_radius;
  w.proximity_range = s.proximity_range;
  w.plant_ray_range = s.plant_ray_range;
  w.smell_range = s.smell_range;
  out->bodies.resize(v.bodies.size());
  for (size_t i = 0; i < v.bodies.size(); ++i) {
    const BodyInView& b = v.bodies[i];
    out->bodies[i] = {b.x, b.y, b.heading, b.left, b.right, b.collided, b.collisions, b.plants_eaten};
  }
  detail::point(out->msg.bodies, out->bodies);
  flatten(v.plants, &out->plants);
  detail::point(out->msg.plants, out->plants);
}

std::string from_wire(const swarm_dds_ArenaView& in, uint32_t robots, ArenaView* out) {
  const swarm_dds_ViewShape& s = in.shape;
  if (in.bodies._length > robots) return "view with more robots than " + std::to_string(robots);
  if (in.season < 1 || in.season > 3) return "view season " + std::to_string(in.season);
  if (s.boxes._length % 4 != 0 || s.walls._length % 4 != 0 || in.plants._length % 2 != 0) {
    return "view with a box, wall or plant cut short";
  }
  if (in.plants._length / 2 > kMaxViewPlants) return "view with more than " + std::to_string(kMaxViewPlants) + " plants";
  const float numbers[] = {s.width, s.height, s.robot_diameter, s.plant_radius, s.proximity_range, s.plant_ray_range,
                           s.smell_range};
  bool ok = finite(s.boxes) && finite(s.walls) && finite(in.plants);
  for (float f : numbers) ok = ok && std::isfinite(f);
  for (uint32_t i = 0; i < in.bodies._length && ok; ++i) {
    const swarm_dds_ViewBody& b = in.bodies._buffer[i];
    ok = std::isfinite(b.x) && std::isfinite(b.y) && std::isfinite(b.heading) && std::isfinite(b.left) &&
         std::isfinite(b.right);
  }
  if (!ok) return "view with a number that is not finite";
  if (!(s.width > 0) || !(s.height > 0)) return "view of an arena without a size";
  out->tick = in.tick;
  out->season = in.season;
  out->shape = {s.width,          s.height,        groups_of<4>(s.boxes),     groups_of<4>(s.walls),
                s.robot_diameter, s.plant_radius,  s.proximity_range,         s.plant_ray_range,
                s.smell_range};
  out->bodies.resize(in.bodies._length);
  for (uint32_t i = 0; i < in.bodies._length; ++i) {
    const swarm_dds_ViewBody& b = in.bodies._buffer[i];
    out->bodies[i] = {b.x, b.y, b.heading, b.left, b.right, b.collided, b.collisions, b.plants_eaten};
  }
  out->plants = groups_of<2>(in.plants);
  out->minds.clear();
  return "";
}

}  // namespace swarm::dds
