// Same seed and motors -> bit-identical state; save/restore continues
// bit-identically: determinism is tested, not hoped for.

#include <gtest/gtest.h>

#include "world_server/world.h"
#include "world_state.pb.h"
#include "world_test_util.h"

namespace swarm::world {
namespace {

WorldDef three_seasons(uint64_t seed) {
  WorldDef def;
  def.seed = seed;
  def.schedule = {{0, 2}, {3000, 3}, {6000, 1}};
  return def;
}

uint64_t run_hash(const WorldDef& def, uint64_t motor_seed, int ticks) {
  World w(def);
  Rng rng(motor_seed, 5);
  for (int t = 0; t < ticks; ++t) w.step(testing::random_motors(rng, def.robot_count, 2.5));
  return w.state_hash();
}

TEST(WorldDeterminismTest, HashAfter10000TicksIsIdenticalForTheSameSeed) {
  const uint64_t a = run_hash(three_seasons(42), 1, 10000);
  const uint64_t b = run_hash(three_seasons(42), 1, 10000);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, run_hash(three_seasons(43), 1, 10000));
  EXPECT_NE(a, run_hash(three_seasons(42), 2, 10000));  // other motors, other state
}

TEST(WorldDeterminismTest, HashCoversPosesPlantsAndTick) {
  World a(WorldDef{}), b(WorldDef{});
  EXPECT_EQ(a.state_hash(), b.state_hash());
  std::vector<Pose> p = a.poses();
  p[0].heading = p[0].heading > 0 ? p[0].heading - 1e-9 : p[0].heading + 1e-9;
  ASSERT_EQ(b.set_poses(p), "");
  EXPECT_NE(a.state_hash(), b.state_hash());
  World c(WorldDef{});
  std::vector<Vec2> plants = c.plants();
  plants.pop_back();
  ASSERT_EQ(c.set_plants(plants), "");
  EXPECT_NE(a.state_hash(), c.state_hash());
  World d(WorldDef{});
  d.step(std::vector<Motor>(50));
  EXPECT_NE(a.state_hash(), d.state_hash());
}

TEST(WorldDeterminismTest, SavedAndRestoredWorldContinuesBitIdentically) {
  const WorldDef def = three_seasons(7);
  World original(def);
  Rng rng(3, 3);
  for (int t = 0; t < 2500; ++t) original.step(testing::random_motors(rng, def.robot_count, 2.5));

  proto::WorldState saved;
  original.save(&saved);
  std::string bytes;
  ASSERT_TRUE(saved.SerializeToString(&bytes));
  proto::WorldState parsed;
  ASSERT_TRUE(parsed.ParseFromString(bytes));

  World restored(def);  // a fresh world at tick 0
  ASSERT_EQ(restored.restore(parsed), "");
  EXPECT_EQ(restored.tick(), original.tick());
  EXPECT_EQ(restored.state_hash(), original.state_hash());
  EXPECT_EQ(restored.sensors(), original.sensors());

  // Across the season switches at 3000 and 6000.
  for (int t = 0; t < 4000; ++t) {
    const std::vector<Motor> m = testing::random_motors(rng, def.robot_count, 2.5);
    original.step(m);
    restored.step(m);
    ASSERT_EQ(restored.state_hash(), original.state_hash()) << "tick " << original.tick();
  }
  EXPECT_EQ(restored.sensors(), original.sensors());
  EXPECT_EQ(restored.plants_eaten(), original.plants_eaten());
  EXPECT_EQ(restored.collisions(), original.collisions());
  EXPECT_EQ(restored.season(), 1);
}

TEST(WorldDeterminismTest, RestoreRefusesAStateFromAnotherDefAndKeepsTheWorld) {
  World a(three_seasons(1)), b(three_seasons(2));
  proto::WorldState s;
  a.save(&s);
  const uint64_t before = b.state_hash();
  EXPECT_NE(b.restore(s), "");
  EXPECT_EQ(b.state_hash(), before);
}

TEST(WorldDeterminismTest, RestoreRefusesOverlappingRobotsAndBadRng) {
  const WorldDef def = three_seasons(1);
  World a(def);
  proto::WorldState s;
  a.save(&s);
  proto::WorldState overlap = s;
  overlap.mutable_robots(1)->set_x(s.robots(0).x());
  overlap.mutable_robots(1)->set_y(s.robots(0).y());
  EXPECT_NE(a.restore(overlap).find("overlap"), std::string::npos);
  proto::WorldState rng = s;
  rng.clear_plant_rng();
  EXPECT_NE(a.restore(rng), "");
  proto::WorldState season = s;
  season.set_season(3);
  EXPECT_NE(a.restore(season), "");
  EXPECT_EQ(a.restore(s), "");
}

TEST(WorldDeterminismTest, CopiedWorldEvolvesLikeTheOriginal) {
  World a(three_seasons(5));
  World b = a;
  Rng rng(1, 2);
  for (int t = 0; t < 500; ++t) {
    const std::vector<Motor> m = testing::random_motors(rng, 50, 2.0);
    a.step(m);
    b.step(m);
  }
  EXPECT_EQ(a.state_hash(), b.state_hash());
}

}  // namespace
}  // namespace swarm::world
