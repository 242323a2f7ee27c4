// World units to pixels: the arena fitted, centred, aspect kept, y flipped.
#include "view/transform.h"

#include <gtest/gtest.h>

namespace swarm::view {
namespace {

TEST(TransformTest, FitsTheArenaCentredWithItsAspectAndYUp) {
  const Transform t(200, 100, 420, 420, 10);  // width-bound: 2 px a unit
  EXPECT_DOUBLE_EQ(t.scale(), 2.0);
  const Pixel low_left = t.to_pixel(0, 0), up_right = t.to_pixel(200, 100);
  EXPECT_DOUBLE_EQ(low_left.x, 10);
  EXPECT_DOUBLE_EQ(up_right.x, 410);
  // 200 px of arena height centred in 420: from y 110 (top) to 310 (bottom).
  EXPECT_DOUBLE_EQ(low_left.y, 310);
  EXPECT_DOUBLE_EQ(up_right.y, 110);
}

TEST(TransformTest, HeightBoundPicturesCentreTheArenaAcross) {
  const Transform t(200, 100, 1000, 120, 10);  // 100 px for 100 units
  EXPECT_DOUBLE_EQ(t.scale(), 1.0);
  EXPECT_DOUBLE_EQ(t.to_pixel(0, 0).x, 400);
  EXPECT_DOUBLE_EQ(t.to_pixel(200, 0).x, 600);
}

TEST(TransformTest, ToWorldUndoesToPixel) {
  const Transform t(1024, 536, 1280, 720);
  double x = 0, y = 0;
  t.to_world(t.to_pixel(333.25, 12.5), &x, &y);
  EXPECT_NEAR(x, 333.25, 1e-9);
  EXPECT_NEAR(y, 12.5, 1e-9);
}

}  // namespace
}  // namespace swarm::view
