// MotorCommand <-> swarm_dds_Motor (dds/wire_motor.h): every field both
// ways. A motor is never refused at the wire: WorldNode judges it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dds/wire_motor.h"
#include "tests/filled_messages.h"

namespace swarm::dds {
namespace {

using swarm::test::expect_same;
using swarm::test::filled_motor;

SWARM_EXPECT_FIELDS(swarm_dds_Motor, 5);

class WireMotorTest : public ::testing::Test {
 protected:
  // The filled command as a robot writes it, built apart from to_wire.
  WireMotorTest() : want_(filled_motor()) {
    w_.robot_id = want_.robot_id;
    w_.tick = want_.tick;
    w_.left = want_.motor.left;
    w_.right = want_.motor.right;
    w_.reported = want_.reported;
  }
  MotorCommand want_;
  swarm_dds_Motor w_{};
};

TEST_F(WireMotorTest, EncodingFillsEveryWireField) {
  swarm_dds_Motor out{};
  to_wire(want_, &out);
  EXPECT_EQ(out.robot_id, w_.robot_id);
  EXPECT_EQ(out.tick, w_.tick);
  EXPECT_EQ(out.left, w_.left);
  EXPECT_EQ(out.right, w_.right);
  EXPECT_EQ(out.reported, w_.reported);
}

TEST_F(WireMotorTest, AnHonestMotorIsAcceptedWithEveryField) {
  MotorCommand got;
  ASSERT_EQ(from_wire(w_, &got), "");
  expect_same(got, want_);
}

TEST_F(WireMotorTest, EveryFieldSurvivesTheRoundTrip) {
  swarm_dds_Motor out{};
  to_wire(want_, &out);
  MotorCommand back;
  ASSERT_EQ(from_wire(out, &back), "");
  expect_same(back, want_);
}

TEST_F(WireMotorTest, NaNWheelsAndAnyRobotPassOnForTheWorldToJudge) {
  w_.left = std::numeric_limits<float>::quiet_NaN();
  w_.robot_id = 0xFFFFFFF0u;
  MotorCommand got;
  ASSERT_EQ(from_wire(w_, &got), "");
  EXPECT_TRUE(std::isnan(got.motor.left));
  EXPECT_EQ(got.robot_id, 0xFFFFFFF0u);
}

}  // namespace
}  // namespace swarm::dds
