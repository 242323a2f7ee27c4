// The robot's side of joining: asks repeated until answered, the id taken
// from a grant, a refusal recognised and explained.
#include "robot_node/joiner.h"

#include <gtest/gtest.h>

namespace swarm::robot {
namespace {

constexpr uint32_t kAny = Joiner::kAnyId;

TEST(JoinerTest, AsksAgainUntilAnswered) {
  Joiner j(7, kAny, 0.5);
  auto a = j.due(false, 0.0);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->nonce, 7u);
  EXPECT_EQ(a->id, kAny);
  EXPECT_FALSE(a->ready);
  EXPECT_FALSE(j.due(false, 0.2));  // not yet
  EXPECT_TRUE(j.due(false, 0.6));   // the world may not have heard
  j.on_reply(8, 3, false);          // someone else's answer
  EXPECT_FALSE(j.answered(false));
  j.on_reply(7, 3, false);
  EXPECT_TRUE(j.answered(false));
  EXPECT_FALSE(j.due(false, 9.0));
  EXPECT_EQ(j.id(), 3u);
  const auto ready = j.due(true, 9.0);
  ASSERT_TRUE(ready);
  EXPECT_EQ(ready->id, 3u);  // the granted id
  EXPECT_TRUE(ready->ready);
  j.on_reply(7, 3, true);
  EXPECT_TRUE(j.answered(true));
  EXPECT_FALSE(j.refused());
}

TEST(JoinerTest, ARefusedIdIsExplained) {
  Joiner j(7, 1);
  j.on_reply(7, kAny, false);
  EXPECT_TRUE(j.refused());
  EXPECT_NE(j.why_refused().find("refused id 1: another robot process holds it"),
            std::string::npos);
  EXPECT_FALSE(j.due(true, 5.0));  // nothing more to ask
}

TEST(JoinerTest, NoFreeIdIsExplained) {
  Joiner j(7, kAny);
  j.on_reply(7, kAny, false);
  EXPECT_TRUE(j.refused());
  EXPECT_EQ(j.why_refused(), "the world has no free robot id");
}

}  // namespace
}  // namespace swarm::robot
