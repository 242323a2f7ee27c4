#pragma once
// A small arena whose every number is chosen to be checked by eye: 200 x 100
// units, one box, one thin wall, two robots and three plants at known spots.

#include "core/arena_view.h"

namespace swarm::view::test {

inline ArenaView small_arena() {
  ArenaView v;
  v.tick = 1000;
  v.season = 2;
  v.shape.width = 200;
  v.shape.height = 100;
  v.shape.boxes = {{150, 10, 170, 30}};
  v.shape.walls = {{100, 60, 100, 90}};
  v.shape.robot_diameter = 10;
  v.shape.plant_radius = 4;
  v.shape.proximity_range = 20;
  v.shape.plant_ray_range = 20;
  v.shape.smell_range = 50;
  BodyInView a;  // facing +x, 15 units from the wall at x = 100 (centre to wall)
  a.x = 85;
  a.y = 75;
  a.heading = 0;
  BodyInView b;  // facing +y, near the bottom left
  b.x = 30;
  b.y = 20;
  b.heading = 1.5707964f;
  b.collided = true;
  v.bodies = {a, b};
  v.plants = {{30, 38}, {60, 75}, {180, 80}};
  MindInView ma, mb;
  ma.tau = 64;
  ma.fitness = 1.5;
  ma.lineage = 7;
  mb.tau = 2048;
  mb.fitness = 3;
  mb.lineage = 7;
  v.minds = {ma, mb};
  return v;
}

}  // namespace swarm::view::test
