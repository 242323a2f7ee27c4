#pragma once
// The robot body (paper §3.2, docs/design.md, "Defaults for what the paper leaves open"): the world moves and senses it,
// the robot's controller drives it within its wheel speed limit. One
// definition, so that both sides agree on the limits.

#include "core/def_error.h"

namespace swarm {

struct BodyDef {
  double diameter = 9.0;
  double max_speed = 2.0;        // per wheel and for the body, units/tick
  double max_turn_deg = 8.0;     // heading change per tick, clamped
  double proximity_range = 14.0; // from the body's surface (1.5 diameters)
  double plant_ray_range = 14.0; // from the body's surface
  double smell_range = 128.0;    // from the body's surface (~14 diameters)
  // Moves are cut this far short of contact so that rounding can never make
  // two bodies (or a body and a wall) overlap.
  double contact_skin = 1e-6;
  // Initial placement draws at most this many positions per robot.
  int max_draws = 100000;
};

// Field names as in BodyDef (the world reports them under "body.").
DefError validate(const BodyDef& b);

}  // namespace swarm
