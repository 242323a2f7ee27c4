// The geometry primitives under the phases, on hand-worked cases.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/rng.h"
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
