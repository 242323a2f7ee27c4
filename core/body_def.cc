#include "core/body_def.h"

#include <cmath>
#include <sstream>

namespace swarm {
namespace {

bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }

std::string got(double v) {
  std::ostringstream os;
  os << "(got " << v << ")";
  return os.str();
}

}  // namespace

DefError validate(const BodyDef& b) {
  if (!finite_positive(b.diameter)) return {"diameter", "must be finite and > 0 " + got(b.diameter)};
  // 0 would be a robot that cannot move, and the controller scales by it.
  if (!finite_positive(b.max_speed)) return {"max_speed", "must be finite and > 0 " + got(b.max_speed)};
  if (!std::isfinite(b.max_turn_deg) || b.max_turn_deg < 0.0 || b.max_turn_deg > 180.0) {
    return {"max_turn_deg", "must be in [0, 180] " + got(b.max_turn_deg)};
  }
  if (!finite_positive(b.proximity_range)) {
    return {"proximity_range", "must be finite and > 0 " + got(b.proximity_range)};
  }
  if (!finite_positive(b.plant_ray_range)) {
    return {"plant_ray_range", "must be finite and > 0 " + got(b.plant_ray_range)};
  }
  if (!finite_positive(b.smell_range)) return {"smell_range", "must be finite and > 0 " + got(b.smell_range)};
  if (!std::isfinite(b.contact_skin) || b.contact_skin < 0.0 || b.contact_skin > b.diameter / 100.0) {
    return {"contact_skin", "must be in [0, diameter/100] " + got(b.contact_skin)};
  }
  if (b.max_draws < 1) return {"max_draws", "must be >= 1 " + got(b.max_draws)};
  return {};
}

}  // namespace swarm
