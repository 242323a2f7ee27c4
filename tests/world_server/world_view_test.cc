// The world as watchers see it (world_server/world_view.h): the shape from
// the def, every robot's body and every plant at the tick, and who
// collided in the last step.
#include "world_server/world_view.h"

#include <gtest/gtest.h>

#include <vector>

#include "world_test_util.h"

namespace swarm::world {
namespace {

TEST(ArenaViewTest, TheShapeIsTheDefs) {
  const WorldDef def;
  const ArenaShape s = arena_shape(def);
  EXPECT_EQ(s.width, static_cast<float>(def.arena.width));
  EXPECT_EQ(s.height, static_cast<float>(def.arena.height));
  ASSERT_EQ(s.boxes.size(), def.arena.boxes.size());
  EXPECT_EQ(s.boxes[0][2], static_cast<float>(def.arena.boxes[0].x1));
  ASSERT_EQ(s.walls.size(), def.arena.walls.size());
  EXPECT_EQ(s.walls.back()[3], static_cast<float>(def.arena.walls.back().b.y));
  EXPECT_EQ(s.robot_diameter, static_cast<float>(def.body.diameter));
  EXPECT_EQ(s.plant_radius, static_cast<float>(def.plants.radius));
  EXPECT_EQ(s.smell_range, static_cast<float>(def.body.smell_range));
}

// A robot driven into a wall collides at every step, and the view says so;
// its poses, wheels and plants are the world's.
TEST(ArenaViewTest, AViewHoldsTheBodiesAndPlantsAndWhoCollidedInTheLastStep) {
  WorldDef def;
  def.robot_count = 2;
  World w(def);
  ASSERT_EQ(w.set_poses(std::vector<Pose>{{4.6, 100.0, 3.14159}, {500.0, 250.0, 0.0}}), "");
  ArenaView first = arena_view(w, false);
  EXPECT_EQ(first.shape.width, 0.0f);  // not asked for
  EXPECT_FALSE(first.bodies[0].collided);
  const std::vector<Motor> motors{{2.0f, 2.0f}, {0.5f, 1.0f}};
  for (int i = 0; i < 3; ++i) w.step(motors);
  const ArenaView v = arena_view(w, true);
  EXPECT_EQ(v.tick, 3u);
  EXPECT_EQ(v.season, w.season());
  EXPECT_GT(v.shape.width, 0.0f);
  ASSERT_EQ(v.bodies.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(v.bodies[i].x, static_cast<float>(w.poses()[i].x));
    EXPECT_EQ(v.bodies[i].y, static_cast<float>(w.poses()[i].y));
    EXPECT_EQ(v.bodies[i].heading, static_cast<float>(w.poses()[i].heading));
    EXPECT_EQ(v.bodies[i].collisions, w.collisions()[i]);
    EXPECT_EQ(v.bodies[i].plants_eaten, w.plants_eaten_total()[i]);
  }
  EXPECT_TRUE(v.bodies[0].collided);
  EXPECT_EQ(v.bodies[0].collisions, 3u);
  EXPECT_FALSE(v.bodies[1].collided);
  // The wheels as applied: the turn clamp taken back into them.
  EXPECT_FLOAT_EQ(v.bodies[1].left + v.bodies[1].right, 1.5f);
  EXPECT_LT(v.bodies[1].right - v.bodies[1].left, 0.5f + 1e-6f);
  ASSERT_EQ(v.plants.size(), w.plants().size());
  EXPECT_EQ(v.plants[0][0], static_cast<float>(w.plants()[0].x));
  // A step that turns it away from the wall: no collision in it.
  w.step(std::vector<Motor>{{-2.0f, -2.0f}, {0.5f, 1.0f}});
  EXPECT_FALSE(arena_view(w, false).bodies[0].collided);
  EXPECT_TRUE(v.minds.empty());
}

}  // namespace
}  // namespace swarm::world
