// Frame <-> swarm_dds_Frame (dds/wire_frame.h): every field both ways, and
// each reason a received frame is refused, on samples built by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "dds/wire_frame.h"
#include "tests/dds/wire_test_util.h"
#include "tests/filled_messages.h"

namespace swarm::dds {
namespace {

using swarm::test::expect_same;
using swarm::test::filled_frame;
using testing::point_at;
using testing::values_of;

SWARM_EXPECT_FIELDS(swarm_dds_Frame, 5);

class WireFrameTest : public ::testing::Test {
 protected:
  // The filled frame as the world writes it, built field by field apart
  // from to_wire: sensors robot-major.
  WireFrameTest() : want_(filled_frame()) {
    for (const Sensors& s : want_.sensors) sensors_.insert(sensors_.end(), s.begin(), s.end());
    plants_.assign(want_.plants_eaten.begin(), want_.plants_eaten.end());
    w_.tick = want_.tick;
    w_.season = want_.season;
    w_.robots = robots();
    point_at(w_.sensors, sensors_);
    point_at(w_.plants_eaten, plants_);
  }
  uint32_t robots() const { return static_cast<uint32_t>(want_.sensors.size()); }
  std::string decode(uint32_t only = kAllSlots) {
    point_at(w_.sensors, sensors_);
    point_at(w_.plants_eaten, plants_);
    return from_wire(w_, robots(), &got_, only);
  }

  Frame want_;
  std::vector<float> sensors_;
  std::vector<int32_t> plants_;
  swarm_dds_Frame w_{};
  Frame got_;
};

TEST_F(WireFrameTest, EncodingFillsEveryWireField) {
  WireFrame out;
  to_wire(want_, &out);
  EXPECT_EQ(out.msg.tick, w_.tick);
  EXPECT_EQ(out.msg.season, w_.season);
  EXPECT_EQ(out.msg.robots, w_.robots);
  EXPECT_EQ(values_of(out.msg.sensors), sensors_);
  EXPECT_EQ(values_of(out.msg.plants_eaten), plants_);
}

TEST_F(WireFrameTest, AnHonestFrameIsAcceptedWithEveryField) {
  ASSERT_EQ(decode(), "");
  expect_same(got_, want_);
}

TEST_F(WireFrameTest, EveryFieldSurvivesTheRoundTrip) {
  WireFrame out;
  to_wire(want_, &out);
  Frame back;
  ASSERT_EQ(from_wire(out.msg, robots(), &back), "");
  expect_same(back, want_);
}

TEST_F(WireFrameTest, ARobotChecksAndCopiesOnlyItsOwnSlot) {
  got_.sensors.assign(robots(), Sensors{});
  got_.plants_eaten.assign(robots(), -7);  // what slots 0 and 2 held before
  sensors_[0] = std::numeric_limits<float>::quiet_NaN();  // slot 0: not ours, not checked
  ASSERT_EQ(decode(1), "");
  EXPECT_EQ(got_.tick, want_.tick);
  EXPECT_EQ(got_.sensors[1], want_.sensors[1]);
  EXPECT_EQ(got_.plants_eaten, (std::vector<int>{-7, want_.plants_eaten[1], -7}));
  EXPECT_EQ(got_.sensors[0], Sensors{});
}

TEST_F(WireFrameTest, AFrameForAnotherRobotCountIsRefused) {
  EXPECT_EQ(from_wire(w_, robots() + 1, &got_), "frame for 3 robots, expected 4");
}

TEST_F(WireFrameTest, AFrameWhoseSensorsDoNotMatchItsRobotCountIsRefused) {
  sensors_.pop_back();
  EXPECT_EQ(decode(), "frame arrays do not match its robot count");
}

TEST_F(WireFrameTest, AFrameWhosePlantsDoNotMatchItsRobotCountIsRefused) {
  plants_.push_back(1);
  // The shape is checked whole even by a robot reading its own slot only.
  EXPECT_EQ(decode(0), "frame arrays do not match its robot count");
}

TEST_F(WireFrameTest, AFrameOutsideSeasonsOneToThreeIsRefused) {
  w_.season = 0;
  EXPECT_EQ(decode(), "frame season 0");
  w_.season = 4;
  EXPECT_EQ(decode(), "frame season 4");
  w_.season = 1;
  EXPECT_EQ(decode(), "");
  w_.season = 3;
  EXPECT_EQ(decode(), "");
}

TEST_F(WireFrameTest, AFrameWithoutTheReadersSlotIsRefused) {
  EXPECT_EQ(decode(robots()), "frame has no slot for robot 3");
}

TEST_F(WireFrameTest, ASensorOutsideZeroToOneOrNaNIsRefused) {
  for (float bad : {-0.001f, 1.001f, std::numeric_limits<float>::quiet_NaN(),
                    std::numeric_limits<float>::infinity()}) {
    sensors_.back() = bad;
    EXPECT_EQ(decode(), "sensor value outside [0,1] or NaN") << bad;
  }
  for (float edge : {0.0f, 1.0f}) {
    sensors_.back() = edge;
    EXPECT_EQ(decode(), "") << edge;
  }
}

TEST_F(WireFrameTest, PlantsEatenOutsideZeroToAThousandAreRefused) {
  const std::string last = std::to_string(robots() - 1);
  for (int32_t bad : {-1, 1001}) {
    plants_.back() = bad;
    EXPECT_EQ(decode(), "robot " + last + " ate " + std::to_string(bad) + " plants in one tick, outside [0, 1000]");
  }
  for (int32_t edge : {0, 1000}) {
    plants_.back() = edge;
    EXPECT_EQ(decode(), "") << edge;
  }
}

// Issue 33: a forged frame had every robot eat 1,000 plants a tick in an
// arena of 50. A robot bounds them by what its run's arena holds.
TEST_F(WireFrameTest, PlantsEatenBeyondWhatTheArenaHoldsAreRefused) {
  point_at(w_.sensors, sensors_);
  plants_.back() = 51;
  point_at(w_.plants_eaten, plants_);
  EXPECT_EQ(from_wire(w_, robots(), &got_, kAllSlots, 50),
            "robot " + std::to_string(robots() - 1) + " ate 51 plants in one tick, outside [0, 50]");
  plants_.back() = 50;
  point_at(w_.plants_eaten, plants_);
  EXPECT_EQ(from_wire(w_, robots(), &got_, kAllSlots, 50), "");
}

}  // namespace
}  // namespace swarm::dds
