// ArenaView <-> swarm_dds_ArenaView (dds/wire_view.h): every field both
// ways but the minds (they travel in the robots' stats), and each reason a
// received view is refused, on samples built by hand.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "dds/wire_view.h"
#include "tests/dds/wire_test_util.h"
#include "tests/filled_view.h"

namespace swarm::dds {
namespace {

using swarm::test::expect_same;
using swarm::test::filled_view;
using swarm::test::kRobots;
using testing::point_at;
using testing::values_of;

SWARM_EXPECT_FIELDS(swarm_dds_ArenaView, 5);
SWARM_EXPECT_FIELDS(swarm_dds_ViewShape, 9);
SWARM_EXPECT_FIELDS(swarm_dds_ViewBody, 8);

class WireViewTest : public ::testing::Test {
 protected:
  // The filled view as the world writes it, built apart from to_wire.
  WireViewTest() : want_(filled_view(false)) {
    const ArenaShape& s = want_.shape;
    for (const auto& b : s.boxes) boxes_.insert(boxes_.end(), b.begin(), b.end());
    for (const auto& w : s.walls) walls_.insert(walls_.end(), w.begin(), w.end());
    for (const auto& p : want_.plants) plants_.insert(plants_.end(), p.begin(), p.end());
    for (const BodyInView& b : want_.bodies) {
      bodies_.push_back({b.x, b.y, b.heading, b.left, b.right, b.collided, b.collisions, b.plants_eaten});
    }
    w_.tick = want_.tick;
    w_.season = want_.season;
    w_.shape.width = s.width;
    w_.shape.height = s.height;
    w_.shape.robot_diameter = s.robot_diameter;
    w_.shape.plant_radius = s.plant_radius;
    w_.shape.proximity_range = s.proximity_range;
    w_.shape.plant_ray_range = s.plant_ray_range;
    w_.shape.smell_range = s.smell_range;
  }
  std::string decode() {
    point_at(w_.shape.boxes, boxes_);
    point_at(w_.shape.walls, walls_);
    point_at(w_.bodies, bodies_);
    point_at(w_.plants, plants_);
    return from_wire(w_, kRobots, &got_);
  }

  ArenaView want_;
  std::vector<float> boxes_, walls_, plants_;
  std::vector<swarm_dds_ViewBody> bodies_;
  swarm_dds_ArenaView w_{};
  ArenaView got_;
};

TEST_F(WireViewTest, EncodingFillsEveryWireField) {
  WireView out;
  to_wire(want_, &out);
  EXPECT_EQ(out.msg.tick, w_.tick);
  EXPECT_EQ(out.msg.season, w_.season);
  EXPECT_EQ(out.msg.shape.width, w_.shape.width);
  EXPECT_EQ(out.msg.shape.height, w_.shape.height);
  EXPECT_EQ(values_of(out.msg.shape.boxes), boxes_);
  EXPECT_EQ(values_of(out.msg.shape.walls), walls_);
  EXPECT_EQ(out.msg.shape.robot_diameter, w_.shape.robot_diameter);
  EXPECT_EQ(out.msg.shape.plant_radius, w_.shape.plant_radius);
  EXPECT_EQ(out.msg.shape.proximity_range, w_.shape.proximity_range);
  EXPECT_EQ(out.msg.shape.plant_ray_range, w_.shape.plant_ray_range);
  EXPECT_EQ(out.msg.shape.smell_range, w_.shape.smell_range);
  ASSERT_EQ(out.msg.bodies._length, bodies_.size());
  for (size_t i = 0; i < bodies_.size(); ++i) {
    SCOPED_TRACE("body " + std::to_string(i));
    const swarm_dds_ViewBody& got = out.msg.bodies._buffer[i];
    const swarm_dds_ViewBody& want = bodies_[i];
    EXPECT_EQ(got.x, want.x);
    EXPECT_EQ(got.y, want.y);
    EXPECT_EQ(got.heading, want.heading);
    EXPECT_EQ(got.left, want.left);
    EXPECT_EQ(got.right, want.right);
    EXPECT_EQ(got.collided, want.collided);
    EXPECT_EQ(got.collisions, want.collisions);
    EXPECT_EQ(got.plants_eaten, want.plants_eaten);
  }
  EXPECT_EQ(values_of(out.msg.plants), plants_);
}

TEST_F(WireViewTest, AnHonestViewIsAcceptedWithEveryField) {
  ASSERT_EQ(decode(), "");
  expect_same(got_, want_);
}

TEST_F(WireViewTest, EveryFieldButTheMindsSurvivesTheRoundTrip) {
  WireView out;
  to_wire(filled_view(true), &out);
  ArenaView back;
  ASSERT_EQ(from_wire(out.msg, kRobots, &back), "");
  expect_same(back, want_);  // minds: none
}

TEST_F(WireViewTest, AViewOfMoreRobotsThanTheSwarmIsRefused) {
  bodies_.resize(kRobots + 1, bodies_[0]);
  EXPECT_EQ(decode(), "view with more robots than 5");
  bodies_.resize(kRobots);
  EXPECT_EQ(decode(), "");
}

TEST_F(WireViewTest, AViewOfASeasonOutsideOneToThreeIsRefused) {
  w_.season = 4;
  EXPECT_EQ(decode(), "view season 4");
  w_.season = 0;
  EXPECT_EQ(decode(), "view season 0");
}

TEST_F(WireViewTest, ABoxAWallOrAPlantCutShortIsRefused) {
  boxes_.pop_back();
  EXPECT_EQ(decode(), "view with a box, wall or plant cut short");
  boxes_.push_back(1);
  walls_.push_back(1);
  EXPECT_EQ(decode(), "view with a box, wall or plant cut short");
  walls_.pop_back();
  plants_.push_back(1);
  EXPECT_EQ(decode(), "view with a box, wall or plant cut short");
}

TEST_F(WireViewTest, AViewOfTooManyPlantsIsRefused) {
  plants_.assign(2 * (kMaxViewPlants + 1), 1.0f);
  EXPECT_EQ(decode(), "view with more than 100000 plants");
  plants_.resize(2 * kMaxViewPlants);
  EXPECT_EQ(decode(), "");
}

TEST_F(WireViewTest, ANumberThatIsNotFiniteIsRefused) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  bodies_[1].heading = nan;
  EXPECT_EQ(decode(), "view with a number that is not finite");
  bodies_[1].heading = 0;
  plants_[3] = std::numeric_limits<float>::infinity();
  EXPECT_EQ(decode(), "view with a number that is not finite");
  plants_[3] = 0;
  w_.shape.smell_range = nan;
  EXPECT_EQ(decode(), "view with a number that is not finite");
}

TEST_F(WireViewTest, AnArenaWithoutASizeIsRefused) {
  w_.shape.width = 0;
  EXPECT_EQ(decode(), "view of an arena without a size");
  w_.shape.width = 1;
  w_.shape.height = -1;
  EXPECT_EQ(decode(), "view of an arena without a size");
}

}  // namespace
}  // namespace swarm::dds
