// The scene of one view: what is drawn, in which order, in which colours.
#include "view/scene.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/view/small_arena.h"

namespace swarm::view {
namespace {

size_t count(const Scene& s, Item::Kind k, Rgb colour) {
  return std::count_if(s.items.begin(), s.items.end(), [&](const Item& it) {
    return it.kind == k && (it.style.filled ? it.style.fill : it.style.stroke) == colour;
  });
}

const Item* robot_disc(const Scene& s, int robot) {
  for (const auto& it : s.items) {
    if (it.kind == Item::Kind::kDisc && it.robot == robot) return &it;
  }
  return nullptr;
}

TEST(SceneTest, DrawsTheArenaThePlantsAndEachRobotAtItsPoseInItsColour) {
  const ArenaView v = test::small_arena();
  SceneDef def;
  def.scale = {ColourBy::kTau, 64, 2048};
  const Scene s = make_scene(v, def, nullptr, {});
  EXPECT_EQ(s.width, 200);
  EXPECT_EQ(count(s, Item::Kind::kDisc, plant_colour(2)), 3u);
  EXPECT_EQ(count(s, Item::Kind::kRect, kBox), 1u);
  EXPECT_EQ(count(s, Item::Kind::kLine, kWall), 1u);
  for (int i = 0; i < 2; ++i) {
    const Item* d = robot_disc(s, i);
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->xy[0], v.bodies[i].x);
    EXPECT_EQ(d->xy[1], v.bodies[i].y);
    EXPECT_EQ(d->radius, 5);
    EXPECT_EQ(d->style.fill, robot_colour(def.scale, v.bodies[i], &v.minds[i]));
  }
  EXPECT_EQ(robot_disc(s, 0)->style.fill, ramp(0));  // tau 64
  EXPECT_EQ(robot_disc(s, 1)->style.fill, ramp(1));  // tau 2048
  ASSERT_EQ(s.caption.size(), 1u);
  EXPECT_EQ(s.caption[0], "tick 1000   season 2   2 robots   3 plants");
  EXPECT_EQ(s.legend.title, "tau");
}

TEST(SceneTest, PlantsComeBeforeRobotsSoRobotsAreOnTop) {
  const Scene s = make_scene(test::small_arena(), SceneDef{}, nullptr, {});
  size_t last_plant = 0, first_robot = s.items.size();
  for (size_t i = 0; i < s.items.size(); ++i) {
    if (s.items[i].kind == Item::Kind::kDisc && s.items[i].robot < 0) last_plant = i;
    if (s.items[i].robot >= 0) first_robot = std::min(first_robot, i);
  }
  EXPECT_LT(last_plant, first_robot);
}

TEST(SceneTest, TheSelectedRobotShowsItsRaysItsSmellAndItsNumbers) {
  SceneDef def;
  def.selected = 0;
  const Scene s = make_scene(test::small_arena(), def, nullptr, {});
  EXPECT_EQ(count(s, Item::Kind::kLine, kProximityRay), 5u);
  EXPECT_EQ(count(s, Item::Kind::kLine, kPlantRay), 5u);
  EXPECT_EQ(count(s, Item::Kind::kLine, kSmell), 1u);
  ASSERT_EQ(s.caption.size(), 3u);
  EXPECT_NE(s.caption[2].find("tau 64"), std::string::npos) << s.caption[2];
  def.selected = 7;  // no such robot: nothing selected
  EXPECT_EQ(count(make_scene(test::small_arena(), def, nullptr, {}), Item::Kind::kLine, kProximityRay), 0u);
}

TEST(SceneTest, ATrailBreaksWhereARobotWasPutElsewhere) {
  Trails t(10000);
  ArenaView v = test::small_arena();
  for (uint64_t k = 0; k < 6; ++k) {
    v.tick = 100 * k;
    v.bodies[0].x = k < 3 ? 10.0f + k : 150.0f + k;  // a jump of 140 units after the third
    t.add(v);
  }
  const Scene s = make_scene(v, SceneDef{}, &t, {});
  size_t paths = 0;
  for (const auto& it : s.items) paths += it.kind == Item::Kind::kPath;
  EXPECT_EQ(paths, 3u);  // robot 0's two pieces, robot 1's one
}

TEST(SceneTest, GossipLinksJoinTheRobotsThatTalked) {
  const ArenaView v = test::small_arena();
  const Scene s = make_scene(v, SceneDef{}, nullptr, {{0, 1, 5}, {1, 9, 3}});  // robot 9: none
  ASSERT_EQ(count(s, Item::Kind::kLine, kGossip), 1u);
  SceneDef off;
  off.gossip = false;
  EXPECT_EQ(count(make_scene(v, off, nullptr, {{0, 1, 5}}), Item::Kind::kLine, kGossip), 0u);
}

}  // namespace
}  // namespace swarm::view
