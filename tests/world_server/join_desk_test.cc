// The world's side of joining: free ids granted once, repeated asks answered
// alike, an id held by another robot process refused, a restarted robot
// given back its id once the old holder is absent.
#include "world_server/join_desk.h"

#include <gtest/gtest.h>

#include "tests/world_server/world_test_util.h"

namespace swarm::world {
namespace {

constexpr uint32_t kAny = JoinDesk::kAnyId;

class JoinDeskTest : public ::testing::Test {
 protected:
  JoinDeskTest() : world_(testing::tiny_def(3)), node_(&world_, &bus_, false), desk_(&node_, 3) {}
  // One lockstep tick in which only `answering` robots send their motor.
  void tick(std::initializer_list<uint32_t> answering) {
    node_.publish_frame();
    for (uint32_t id : answering) node_.on_motor(MotorCommand{id, world_.tick(), Motor{}, false});
    node_.finish_tick();
  }
  World world_;
  InMemoryBus bus_;
  WorldNode node_;
  JoinDesk desk_;
};

TEST_F(JoinDeskTest, FreeIdsAreGrantedOnceEach) {
  EXPECT_EQ(desk_.on_join(11, kAny, false).id, 0u);
  EXPECT_EQ(desk_.on_join(12, kAny, false).id, 1u);
  EXPECT_EQ(desk_.on_join(13, kAny, false).id, 2u);
  const auto none = desk_.on_join(14, kAny, false);
  EXPECT_EQ(none.id, kAny);
  EXPECT_EQ(none.why, "no free robot id");
  EXPECT_EQ(node_.present_count(), 0u);  // nobody said ready yet
}

TEST_F(JoinDeskTest, RepeatedAsksGetTheSameAnswer) {
  EXPECT_EQ(desk_.on_join(11, kAny, false).id, 0u);
  EXPECT_EQ(desk_.on_join(11, kAny, false).id, 0u);  // the reply was lost
  const auto ready = desk_.on_join(11, kAny, true);
  EXPECT_EQ(ready.id, 0u);
  EXPECT_TRUE(ready.joined);
  EXPECT_TRUE(node_.present(0));
  const auto again = desk_.on_join(11, kAny, true);
  EXPECT_EQ(again.id, 0u);
  EXPECT_FALSE(again.joined);  // counted in once
}

TEST_F(JoinDeskTest, AnExplicitIdIsGrantedAndThenNotGivenAway) {
  EXPECT_EQ(desk_.on_join(21, 0, false).id, 0u);
  EXPECT_EQ(desk_.on_join(22, kAny, false).id, 1u);  // 0 is taken
}

TEST_F(JoinDeskTest, AnIdHeldByARunningRobotIsRefused) {
  ASSERT_EQ(desk_.on_join(31, 1, true).id, 1u);
  tick({1});
  const auto dup = desk_.on_join(32, 1, false);
  EXPECT_EQ(dup.id, kAny);
  EXPECT_NE(dup.why.find("held by another robot process that is running"), std::string::npos)
      << dup.why;
  EXPECT_EQ(desk_.on_join(32, 1, true).id, kAny);  // and stays refused
  EXPECT_EQ(desk_.holder(1), 31u);
  EXPECT_TRUE(node_.present(1));
}

TEST_F(JoinDeskTest, AnIdGrantedToARobotStillJoiningIsRefused) {
  ASSERT_EQ(desk_.on_join(41, kAny, false).id, 0u);  // discovering its radio
  const auto dup = desk_.on_join(42, 0, false);
  EXPECT_EQ(dup.id, kAny);
  EXPECT_NE(dup.why.find("still joining"), std::string::npos) << dup.why;
  EXPECT_EQ(desk_.on_join(41, kAny, true).id, 0u);  // the first one gets in
}

TEST_F(JoinDeskTest, ARestartedRobotTakesBackItsIdOnceTheOldOneIsAbsent) {
  ASSERT_EQ(desk_.on_join(51, 2, true).id, 2u);
  tick({2});
  tick({});  // the process died: it misses the deadline
  ASSERT_FALSE(node_.present(2));
  const auto back = desk_.on_join(52, 2, false);
  EXPECT_EQ(back.id, 2u) << back.why;
  EXPECT_EQ(desk_.holder(2), 52u);
  EXPECT_TRUE(desk_.on_join(52, 2, true).joined);
  // The old process, were it only frozen, can no longer claim the id.
  EXPECT_EQ(desk_.on_join(51, 2, true).id, kAny);
}

TEST_F(JoinDeskTest, NonsenseIsRefused) {
  EXPECT_EQ(desk_.on_join(61, 3, false).id, kAny);  // out of range
  EXPECT_EQ(desk_.on_join(0, kAny, false).id, kAny);
  EXPECT_EQ(desk_.holder(0), 0u);
}

}  // namespace
}  // namespace swarm::world
