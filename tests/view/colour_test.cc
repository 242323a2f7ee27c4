// The robots' colour scales and their legends.
#include "view/colour.h"

#include <gtest/gtest.h>

#include "tests/view/small_arena.h"

namespace swarm::view {
namespace {

TEST(ColourTest, TheRampRunsFromItsFirstStopToItsLastAndClamps) {
  EXPECT_EQ(ramp(0), (Rgb{50, 20, 110}));
  EXPECT_EQ(ramp(1), (Rgb{250, 215, 60}));
  EXPECT_EQ(ramp(-3), ramp(0));
  EXPECT_EQ(ramp(7), ramp(1));
  EXPECT_EQ(ramp(0.5), (Rgb{200, 50, 110}));  // the middle stop
}

TEST(ColourTest, TauIsOnALogScale) {
  ColourScale s{ColourBy::kTau, 64, 4096};
  MindInView m;
  BodyInView b;
  m.tau = 512;  // the geometric middle of 64 and 4096
  EXPECT_EQ(robot_colour(s, b, &m), ramp(0.5));
  m.tau = 64;
  EXPECT_EQ(robot_colour(s, b, &m), ramp(0));
  m.tau = 9000;
  EXPECT_EQ(robot_colour(s, b, &m), ramp(1));
}

TEST(ColourTest, FitnessIsLinear) {
  ColourScale s{ColourBy::kFitness, 0, 4};
  MindInView m;
  m.fitness = 1;
  EXPECT_EQ(robot_colour(s, BodyInView{}, &m), ramp(0.25));
}

TEST(ColourTest, AMindNotYetKnownIsGreyAndCollisionsNeedNone) {
  BodyInView b;
  b.collided = true;
  for (ColourBy by : {ColourBy::kTau, ColourBy::kFitness, ColourBy::kLineage}) {
    EXPECT_EQ(robot_colour({by, 50, 3000}, b, nullptr), kUnknown) << colour_by_name(by);
  }
  const Rgb hit = robot_colour({ColourBy::kCollision, 0, 0}, b, nullptr);
  b.collided = false;
  EXPECT_NE(hit, robot_colour({ColourBy::kCollision, 0, 0}, b, nullptr));
}

TEST(ColourTest, NamesParseBackAndOthersAreRefused) {
  for (ColourBy by : {ColourBy::kTau, ColourBy::kFitness, ColourBy::kLineage, ColourBy::kCollision}) {
    ColourBy back = ColourBy::kTau;
    ASSERT_TRUE(parse_colour_by(colour_by_name(by), &back));
    EXPECT_EQ(back, by);
  }
  ColourBy c = ColourBy::kTau;
  EXPECT_FALSE(parse_colour_by("Tau", &c));
  EXPECT_FALSE(parse_colour_by("", &c));
}

TEST(ColourTest, TheTauLegendLabelsItsStopsOnTheLogScale) {
  const Legend l = legend({ColourBy::kTau, 64, 4096}, test::small_arena());
  ASSERT_EQ(l.entries.size(), 5u);
  EXPECT_TRUE(l.continuous);
  EXPECT_EQ(l.title, "tau");
  EXPECT_EQ(l.entries[0].label, "64");
  EXPECT_EQ(l.entries[2].label, "512");
  EXPECT_EQ(l.entries[4].label, "4096");
  EXPECT_EQ(l.entries[2].colour, ramp(0.5));
}

TEST(ColourTest, TheLineageLegendListsTheLargestLineagesFirst) {
  ArenaView v = test::small_arena();
  MindInView m;
  m.lineage = 3;
  v.minds.push_back(m);  // lineage 7 holds 2 robots, lineage 3 one
  const Legend l = legend({ColourBy::kLineage, 0, 0}, v);
  ASSERT_EQ(l.entries.size(), 2u);
  EXPECT_EQ(l.entries[0].label, "#7 (2)");
  EXPECT_EQ(l.entries[1].label, "#3 (1)");
  EXPECT_EQ(l.entries[0].colour, robot_colour({ColourBy::kLineage, 0, 0}, BodyInView{}, &v.minds[0]));
  EXPECT_EQ(legend({ColourBy::kLineage, 0, 0}, v, 1).entries.size(), 1u);
}

TEST(ColourTest, NoRobotScaleHoldsAPlantsGreen) {
  // Plants stay told apart from robots: green dominates no stop of the ramp.
  for (int i = 0; i <= 20; ++i) {
    const Rgb c = ramp(i / 20.0);
    EXPECT_FALSE(c.g > c.r && c.g > c.b) << i;
  }
}

}  // namespace
}  // namespace swarm::view
