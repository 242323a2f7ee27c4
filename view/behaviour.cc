#include "view/behaviour.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "view/sight.h"

namespace swarm::view {

void BehaviourMeter::add(const ArenaView& v) {
  const bool next = have_ && v.tick == open_.last.tick + every_ && v.season == open_.w.season &&
                    v.bodies.size() == open_.last.bodies.size();
  const bool full = next && window_ticks_ > 0 && v.tick - open_.w.first_tick > window_ticks_;
  if (have_ && (!next || full)) {
    ArenaView last = open_.last;
    done_.push_back(std::move(open_));
    open_ = Sums{};
    open_.w.first_tick = v.tick;
    open_.w.season = v.season;
    // Contiguous: the counters count on from the window before.
    open_.first = full ? std::move(last) : v;
  } else if (!have_) {
    open_.w.first_tick = v.tick;
    open_.w.season = v.season;
    open_.first = v;
  }
  have_ = true;
  open_.w.last_tick = v.tick;
  ++open_.w.frames;
  const double near = kNearPlantDiameters * v.shape.robot_diameter;
  for (size_t i = 0; i < v.bodies.size(); ++i) {
    const BodyInView& b = v.bodies[i];
    ++open_.w.robot_frames;
    open_.forward += (b.left + b.right) / 2 > 0 ? 1 : 0;
    const double wall = interior_wall_distance(v.shape, b.x, b.y);
    open_.wall += wall;
    open_.near_wall += wall <= kNearWallDiameters * v.shape.robot_diameter ? 1 : 0;
    double nearest = INFINITY;
    for (const auto& p : v.plants) nearest = std::min(nearest, std::hypot(double(p[0]) - b.x, double(p[1]) - b.y));
    open_.near += nearest <= near ? 1 : 0;
    const int smelled = sight_of(v, i).smelled_plant;
    if (smelled >= 0) {
      const auto& p = v.plants[smelled];
      const double to = std::atan2(p[1] - b.y, p[0] - b.x);
      open_.align += std::cos(to - b.heading);
      ++open_.w.smelling_frames;
    }
  }
  open_.last = v;
}

BehaviourWindow BehaviourMeter::finish(const Sums& s) {
  BehaviourWindow w = s.w;
  if (w.robot_frames == 0) return w;
  const double n = double(w.robot_frames);
  w.forward = s.forward / n;
  w.wall_distance = s.wall / n;
  w.near_walls = s.near_wall / n;
  w.near_plants = s.near / n;
  w.smell_alignment = w.smelling_frames ? s.align / double(w.smelling_frames) : 0;
  const double robot_ticks = double(s.last.tick - s.first.tick) * double(s.last.bodies.size());
  w.counted_ticks = s.last.tick - s.first.tick;
  if (robot_ticks > 0) {
    uint64_t collisions = 0, plants = 0;
    for (size_t i = 0; i < s.last.bodies.size(); ++i) {
      collisions += s.last.bodies[i].collisions - s.first.bodies[i].collisions;
      plants += s.last.bodies[i].plants_eaten - s.first.bodies[i].plants_eaten;
    }
    w.collisions_per_robot_tick = double(collisions) / robot_ticks;
    w.plants_per_robot_tick = double(plants) / robot_ticks;
  }
  return w;
}

std::vector<BehaviourWindow> BehaviourMeter::windows() const {
  std::vector<BehaviourWindow> out;
  for (const auto& s : done_) out.push_back(finish(s));
  if (have_) out.push_back(finish(open_));
  return out;
}

void print_behaviour(const std::vector<BehaviourWindow>& ws, std::ostream& out) {
  out << "ticks                   season  frames  forward  collisions/robot-tick  plants/robot-tick  "
         "wall distance  near walls  near plants  smell alignment\n";
  for (const auto& w : ws) {
    char line[256];
    std::snprintf(line, sizeof line, "%-22s  %6d  %6llu  %7.3f  %21.4f  %17.5f  %13.1f  %10.3f  %11.3f  %15.3f\n",
                  (std::to_string(w.first_tick) + "-" + std::to_string(w.last_tick)).c_str(), w.season,
                  static_cast<unsigned long long>(w.frames), w.forward, w.collisions_per_robot_tick,
                  w.plants_per_robot_tick, w.wall_distance, w.near_walls, w.near_plants, w.smell_alignment);
    out << line;
  }
}

}  // namespace swarm::view
