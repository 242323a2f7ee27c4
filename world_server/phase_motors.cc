// Phase 1: apply motors. Differential drive (paper §3.2):
//
//   l, r   = wheel speeds, NaN -> 0, clamped to [-max_speed, +max_speed]
//   v      = (l + r) / 2                         forward speed, units/tick
//   omega  = clamp((r - l) / diameter, +-max_turn) heading change, rad/tick
//
// The axle is taken as long as the body is wide. Without the clamp a full
// differential (r - l = 4) would turn 4/9 rad = 25 degrees a tick; the
// clamp to max_turn (8 degrees) is the body's turn limit of docs/design.md, "Defaults for what the paper leaves open".
// A robot without a command (motors shorter than the swarm) stands still.

#include <algorithm>
#include <cmath>

#include "world_server/core.h"

namespace swarm::world::detail {

namespace {
double sanitise(float wheel, double max_speed) {
  const double v = static_cast<double>(wheel);
  if (std::isnan(v)) return 0.0;
  return std::clamp(v, -max_speed, max_speed);
}
}  // namespace

void apply_motors(Core& c, std::span<const Motor> motors) {
  const double vmax = c.def.body.max_speed;
  const double inv_axle = 1.0 / c.def.body.diameter;
  const double wmax = c.k.max_turn_rad;
  const size_t n = c.poses.size();
  for (size_t i = 0; i < n; ++i) {
    if (i >= motors.size()) {
      c.speed[i] = c.turn[i] = 0.0;
      continue;
    }
    const double l = sanitise(motors[i].left, vmax);
    const double r = sanitise(motors[i].right, vmax);
    c.speed[i] = 0.5 * (l + r);
    c.turn[i] = std::clamp((r - l) * inv_axle, -wmax, wmax);
  }
}

}  // namespace swarm::world::detail
