// What a robot's sensors see, recomputed from a view for its drawing.
#include "view/sight.h"

#include <gtest/gtest.h>

#include "tests/view/small_arena.h"

namespace swarm::view {
namespace {

TEST(SightTest, AProximityRayStopsAtTheWallAheadAndOthersAtTheirReach) {
  const Sight s = sight_of(test::small_arena(), 0);  // at (85, 75), facing the wall at x = 100
  const double reach = 5 + 20;
  EXPECT_NEAR(s.proximity[2], 15, 1e-6);     // straight ahead
  EXPECT_NEAR(s.proximity[4], reach, 1e-6);  // +90: the boundary at y = 100 is exactly at reach
  EXPECT_NEAR(s.proximity[0], reach, 1e-6);  // -90: open floor
}

TEST(SightTest, APlantRayStopsAtThePlantsDiscAndWallsDoNotHideIt) {
  const Sight s = sight_of(test::small_arena(), 1);  // at (30, 20), facing +y; a plant at (30, 38)
  EXPECT_NEAR(s.plant[2], 38 - 4 - 20, 1e-4);
  EXPECT_NEAR(s.proximity[2], 25, 1e-4);  // plants do not stop proximity rays
}

TEST(SightTest, OtherRobotsStopProximityRays) {
  ArenaView v = test::small_arena();
  v.bodies[1].x = 85;
  v.bodies[1].y = 57;  // 18 below robot 0, whose -90 ray points down: its disc at 13
  EXPECT_NEAR(sight_of(v, 0).proximity[0], 13, 1e-4);
}

TEST(SightTest, SmellIsTheNearestPlantWithinReach) {
  ArenaView v = test::small_arena();
  EXPECT_EQ(sight_of(v, 0).smelled_plant, 1);  // (60, 75), 25 away
  v.plants = {{180, 80}};                      // 95 away, beyond 5 + 50
  EXPECT_EQ(sight_of(v, 0).smelled_plant, -1);
}

}  // namespace
}  // namespace swarm::view
