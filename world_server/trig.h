#pragma once
// sin and cos of one angle, computed by our own code: the same bits on every
// machine (glibc picks an FMA or non-FMA sincos at load time, so libm's bits
// may depend on the CPU), and about twice as fast as libm's sincos here.
// Cody-Waite reduction by pi/2, then fdlibm's minimax kernels for
// |r| <= pi/4 (Sun Microsystems, freely distributable); error below 1 ulp.
// Good for |x| up to ~1e5; headings live in [-pi, pi).

#include <bit>
#include <cmath>
#include <cstdint>

#include "world_server/world_def.h"

namespace swarm::world::geom {

// (cos x, sin x).
inline Vec2 cos_sin(double x) {
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPio2Hi = 1.57079632673412561417e+00;  // 33 bits: k * hi is exact
  constexpr double kPio2Lo = 6.07710050650619224932e-11;
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double k = std::floor(x * kTwoOverPi + 0.5);
  const double r = (x - k * kPio2Hi) - k * kPio2Lo;
  const double z = r * r;
  const double s = r + r * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
  const double c = 1.0 - (0.5 * z - z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6))))));
  // Quadrant q = k mod 4: (c, s), (-s, c), (-c, -s), (s, -c). Chosen with
  // bit operations, not a switch: headings are random across robots, so the
  // switch's jump is hard to predict (cos_sin was most of the move phase's
  // time; this cut the swarm's CPU time by ~2%). The same bits: selection
  // and sign flips are exact.
  const uint64_t q = static_cast<uint64_t>(static_cast<long long>(k));
  const uint64_t odd = uint64_t{0} - (q & 1);  // all ones in quadrants 1 and 3
  const uint64_t cb = std::bit_cast<uint64_t>(c), sb = std::bit_cast<uint64_t>(s);
  const uint64_t xb = (cb & ~odd) | (sb & odd);
  const uint64_t yb = (sb & ~odd) | (cb & odd);
  const uint64_t x_sign = ((q + 1) & 2) << 62;  // quadrants 1 and 2
  const uint64_t y_sign = (q & 2) << 62;        // quadrants 2 and 3
  return {std::bit_cast<double>(xb ^ x_sign), std::bit_cast<double>(yb ^ y_sign)};
}

}  // namespace swarm::world::geom
