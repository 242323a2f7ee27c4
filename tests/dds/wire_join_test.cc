// JoinSample <-> swarm_dds_Join and swarm_dds_JoinReply (dds/wire_join.h):
// every field both ways, and the one reason a received join is refused.
#include <gtest/gtest.h>

#include "dds/wire_join.h"
#include "tests/filled_messages.h"

namespace swarm::dds {
namespace {

using swarm::test::expect_same;
using swarm::test::filled_join;
using swarm::test::kRobots;

SWARM_EXPECT_FIELDS(swarm_dds_Join, 3);
SWARM_EXPECT_FIELDS(swarm_dds_JoinReply, 3);

constexpr uint32_t kAnyId = 0xFFFFFFFFu;

TEST(WireJoinTest, EncodingFillsEveryWireFieldOfAJoinAndOfAReply) {
  const JoinSample want = filled_join();
  swarm_dds_Join join{};
  to_wire(want, &join);
  EXPECT_EQ(join.nonce, want.nonce);
  EXPECT_EQ(join.robot_id, want.robot_id);
  EXPECT_EQ(join.ready, want.ready);
  swarm_dds_JoinReply reply{};
  to_wire(want, &reply);
  EXPECT_EQ(reply.nonce, want.nonce);
  EXPECT_EQ(reply.robot_id, want.robot_id);
  EXPECT_EQ(reply.ready, want.ready);
}

TEST(WireJoinTest, AnHonestJoinAndItsReplyAreAcceptedWithEveryField) {
  const JoinSample want = filled_join();
  const swarm_dds_Join join{want.nonce, want.robot_id, want.ready};
  JoinSample got;
  ASSERT_EQ(from_wire(join, kRobots, &got), "");
  expect_same(got, want);
  const swarm_dds_JoinReply reply{want.nonce, want.robot_id, want.ready};
  JoinSample got_reply;
  ASSERT_EQ(from_wire(reply, &got_reply), "");
  expect_same(got_reply, want);
}

TEST(WireJoinTest, EveryFieldSurvivesTheRoundTrip) {
  const JoinSample want = filled_join();
  swarm_dds_Join join{};
  to_wire(want, &join);
  JoinSample back;
  ASSERT_EQ(from_wire(join, kRobots, &back), "");
  expect_same(back, want);
  swarm_dds_JoinReply reply{};
  to_wire(want, &reply);
  JoinSample back_reply;
  ASSERT_EQ(from_wire(reply, &back_reply), "");
  expect_same(back_reply, want);
}

TEST(WireJoinTest, AJoinAsARobotBeyondTheSwarmIsRefused) {
  JoinSample got;
  EXPECT_EQ(from_wire(swarm_dds_Join{1, kRobots, true}, kRobots, &got), "join as robot 5 of 5");
  EXPECT_EQ(from_wire(swarm_dds_Join{1, kRobots - 1, true}, kRobots, &got), "");
}

TEST(WireJoinTest, AJoinAskingForAnyFreeIdIsAccepted) {
  JoinSample got;
  ASSERT_EQ(from_wire(swarm_dds_Join{1, kAnyId, false}, kRobots, &got), "");
  EXPECT_EQ(got.robot_id, kAnyId);
}

TEST(WireJoinTest, AReplyGrantingNoIdIsAccepted) {
  JoinSample got;
  ASSERT_EQ(from_wire(swarm_dds_JoinReply{1, kAnyId, false}, &got), "");
  EXPECT_EQ(got.robot_id, kAnyId);
}

}  // namespace
}  // namespace swarm::dds
