// The headless drawing: the robots' colours at the robots' pixels, the
// plants' at a plant's, the background elsewhere.
#include "view/canvas.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/view/small_arena.h"

namespace swarm::view {
namespace {

// The pixel half a radius behind a robot's centre (its heading mark runs
// from the centre forwards).
Rgb behind(Canvas& c, const BodyInView& b, float r) {
  const Pixel p = c.transform().to_pixel(b.x - 0.5f * r * std::cos(b.heading), b.y - 0.5f * r * std::sin(b.heading));
  return c.pixel(int(p.x), int(p.y));
}

TEST(CanvasTest, RobotsAndPlantsAreWhereTheViewPutsThem) {
  const ArenaView v = test::small_arena();
  SceneDef def;
  def.scale = {ColourBy::kTau, 64, 2048};
  const Scene s = make_scene(v, def, nullptr, {});
  Canvas c(420, 320);
  c.paint(s);
  EXPECT_EQ(behind(c, v.bodies[0], 5), ramp(0));
  EXPECT_EQ(behind(c, v.bodies[1], 5), ramp(1));
  const Pixel plant = c.transform().to_pixel(180, 80);
  EXPECT_EQ(c.pixel(int(plant.x), int(plant.y)), plant_colour(2));
  const Pixel floor = c.transform().to_pixel(50, 50);
  EXPECT_EQ(c.pixel(int(floor.x), int(floor.y)), kBackground);
  const Pixel box = c.transform().to_pixel(160, 20);
  EXPECT_EQ(c.pixel(int(box.x), int(box.y)), kBox);
}

TEST(CanvasTest, ColouredByCollisionTheRobotThatCollidedIsRed) {
  const ArenaView v = test::small_arena();
  SceneDef def;
  def.scale.by = ColourBy::kCollision;
  Canvas c(420, 320);
  c.paint(make_scene(v, def, nullptr, {}));
  EXPECT_EQ(behind(c, v.bodies[1], 5), robot_colour(def.scale, v.bodies[1], nullptr));
  EXPECT_NE(behind(c, v.bodies[0], 5), behind(c, v.bodies[1], 5));
}

TEST(CanvasTest, TheArenaSitsAboveTheFooter) {
  Canvas c(400, 300);
  const Scene s = make_scene(test::small_arena(), SceneDef{}, nullptr, {});
  c.paint(s);
  const int footer = footer_height(s.caption.size());
  EXPECT_LE(c.transform().to_pixel(0, 0).y, 300 - footer);
  EXPECT_GE(c.transform().to_pixel(0, 100).y, 0);
}

}  // namespace
}  // namespace swarm::view
