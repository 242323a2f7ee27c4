#include "view/scales.h"

#include <algorithm>
#include <cmath>

namespace swarm::view {
namespace {

// 1, 2 or 5 times a power of ten, at least x.
double nice_ceiling(double x) {
  if (!(x > 0)) return 1;
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= x) return m * p;
  }
  return 10 * p;
}

}  // namespace

// The tau range of the run's gene space (idl/experiment.proto's Tau), or
// the robot's defaults (robot_node/robot_def.h) for a fixed tau.
ColourScale scale_of(const proto::ViewHeader* header, ColourBy by) {
  ColourScale s;
  s.by = by;
  if (header && by == ColourBy::kTau && header->experiment().tau().has_self_adaptive()) {
    const auto& sa = header->experiment().tau().self_adaptive();
    if (sa.has_min()) s.lo = sa.min();
    if (sa.has_max()) s.hi = sa.max();
  }
  if (by == ColourBy::kFitness) s.lo = s.hi = 0;
  return s;
}

void widen(ColourScale* s, const ArenaView& v) {
  if (s->by != ColourBy::kFitness) return;
  double most = 0;
  for (const auto& m : v.minds) most = std::max(most, m.fitness);
  s->hi = std::max(s->hi, nice_ceiling(most));
}

}  // namespace swarm::view
