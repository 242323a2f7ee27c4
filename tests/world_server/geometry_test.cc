// The geometry primitives under the phases, on hand-worked cases.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/rng.h"
#include "world_server/geometry.h"
#include "world_server/trig.h"

namespace swarm::world {
namespace {

using geom::make_seg;

TEST(WorldGeometryTest, CosSinAgreesWithLibmWithinAnUlp) {
  Rng rng(1, 1);
  for (int i = 0; i < 100000; ++i) {
    const double x = rng.uniform(-std::numbers::pi, std::numbers::pi);
    const Vec2 cs = geom::cos_sin(x);
    EXPECT_NEAR(cs.x, std::cos(x), 2.3e-16) << x;
    EXPECT_NEAR(cs.y, std::sin(x), 2.3e-16) << x;
  }
  EXPECT_EQ(geom::cos_sin(0.0).x, 1.0);
  EXPECT_EQ(geom::cos_sin(0.0).y, 0.0);
}

// cos_sin as it was written first, with a switch on the quadrant: the
// branch-free selection must give exactly its bits.
Vec2 cos_sin_switch(double x) {
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPio2Hi = 1.57079632673412561417e+00;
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
  switch (static_cast<long long>(k) & 3) {
    case 0: return {c, s};
    case 1: return {-s, c};
    case 2: return {-c, -s};
    default: return {s, -c};
  }
}

TEST(WorldGeometryTest, CosSinQuadrantSelectionGivesTheSwitchsBits) {
  auto same = [](double x) {
    const Vec2 a = geom::cos_sin(x), b = cos_sin_switch(x);
    return std::bit_cast<uint64_t>(a.x) == std::bit_cast<uint64_t>(b.x) &&
           std::bit_cast<uint64_t>(a.y) == std::bit_cast<uint64_t>(b.y);
  };
  Rng rng(3, 11);
  for (int i = 0; i < 200000; ++i) {
    const double x = rng.uniform(-std::numbers::pi, std::numbers::pi);
    ASSERT_TRUE(same(x)) << x;
    const double big = rng.uniform(-1e5, 1e5);
    ASSERT_TRUE(same(big)) << big;
  }
  // Quadrant edges (odd multiples of pi/4) and their neighbours, signed zeros
  // and the heading range's ends.
  for (int m = -41; m <= 41; m += 2) {
    double x = m * std::numbers::pi / 4;
    for (int u = 0; u < 4; ++u) {
      ASSERT_TRUE(same(x)) << x;
      x = std::nextafter(x, 1e9);
    }
  }
  for (double x : {0.0, -0.0, std::numbers::pi, -std::numbers::pi, std::numbers::pi / 2, -std::numbers::pi / 2}) {
    ASSERT_TRUE(same(x)) << x;
  }
}

TEST(WorldGeometryTest, SweptDiscHitsWallFaceAtKnownTime) {
  const geom::Seg wall = make_seg({10, -50}, {10, 50}, false);
  // Point at x = 0 moving +4 against the capsule of radius 4.5: contact at x = 5.5.
  EXPECT_DOUBLE_EQ(geom::sweep_point_capsule({0, 0}, {8, 0}, wall, 4.5), 5.5 / 8.0);
  EXPECT_EQ(geom::sweep_point_capsule({0, 0}, {4, 0}, wall, 4.5), 1.0);   // stops short
  EXPECT_EQ(geom::sweep_point_capsule({0, 0}, {-8, 0}, wall, 4.5), 1.0);  // moving away
}

TEST(WorldGeometryTest, SweptDiscHitsWallEndCap) {
  const geom::Seg wall = make_seg({10, -50}, {10, 0}, false);
  // Passing 3 above the end: hits the rounded end where |p - end| = 4.5.
  const double t = geom::sweep_point_capsule({0, 3}, {20, 0}, wall, 4.5);
  EXPECT_NEAR(0.0 + 20.0 * t, 10.0 - std::sqrt(4.5 * 4.5 - 9.0), 1e-12);
}

TEST(WorldGeometryTest, SweptDiscAlreadyTouchingMayOnlyMoveAway) {
  const geom::Seg wall = make_seg({10, -50}, {10, 50}, false);
  EXPECT_EQ(geom::sweep_point_capsule({6, 0}, {1, 0}, wall, 4.5), 0.0);
  EXPECT_EQ(geom::sweep_point_capsule({6, 0}, {-1, 0}, wall, 4.5), 1.0);
  EXPECT_EQ(geom::sweep_point_circle({0, 0}, {1, 0}, {8, 0}, 9.0), 0.0);
  EXPECT_EQ(geom::sweep_point_circle({0, 0}, {-1, 0}, {8, 0}, 9.0), 1.0);
}

TEST(WorldGeometryTest, RaysHitSegmentsAndCirclesAtKnownDistances) {
  const geom::Seg wall = make_seg({10, -5}, {10, 5}, false);
  EXPECT_DOUBLE_EQ(geom::ray_seg({0, 0}, {1, 0}, wall, 100), 10.0);
  EXPECT_EQ(geom::ray_seg({0, 0}, {0, 1}, wall, 100), 100.0);  // misses
  EXPECT_EQ(geom::ray_seg({0, 0}, {1, 0}, wall, 8), 8.0);      // beyond best
  EXPECT_DOUBLE_EQ(geom::ray_circle({0, 0}, {1, 0}, {10, 0}, 4, 100), 6.0);
  EXPECT_DOUBLE_EQ(geom::ray_circle({0, 0}, {1, 0}, {10, 4}, 4, 100), 10.0);  // tangent
  EXPECT_EQ(geom::ray_circle({0, 0}, {1, 0}, {-10, 0}, 4, 100), 100.0);      // behind
}

}  // namespace
}  // namespace swarm::world
