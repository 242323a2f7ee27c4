#include "core/sender_binding.h"

#include <gtest/gtest.h>

namespace swarm {
namespace {

using V = SenderBinding::Verdict;
const SenderId kRobot{1, 1}, kRogue{2, 2}, kRestarted{3, 3};

// The world's side: robot 1 bound at its join; a second process writing as
// robot 1 is refused and never displaces it; a new join (a restart) moves it.
TEST(SenderBindingTest, ABoundIdHearsOnlyItsSenderUntilBoundAgain) {
  SenderBinding b(4);
  EXPECT_EQ(b.check(1, kRogue, false), V::kUnbound);  // no join yet: nobody speaks for it
  b.bind(1, kRobot);
  EXPECT_EQ(b.check(1, kRobot, false), V::kSame);
  EXPECT_EQ(b.check(1, kRogue, false), V::kOther);
  EXPECT_EQ(b.check(1, kRogue, true), V::kOther);
  EXPECT_EQ(b.check(1, kRobot, false), V::kSame);
  b.bind(1, kRestarted);
  EXPECT_EQ(b.check(1, kRobot, false), V::kOther);
  EXPECT_EQ(b.check(1, kRestarted, false), V::kSame);
  EXPECT_EQ(b.check(7, kRobot, true), V::kUnbound);  // out of range
  EXPECT_EQ(b.bound(2), SenderId{});
}

// The monitor's side for the world: the first to speak is believed.
TEST(SenderBindingTest, TrustOnFirstUseBindsTheFirstKnownSender) {
  SenderBinding b(1);
  EXPECT_EQ(b.check(0, SenderId{}, true), V::kUnbound);  // an unknown sender binds nothing
  EXPECT_EQ(b.check(0, kRobot, true), V::kFirst);
  EXPECT_EQ(b.check(0, kRobot, true), V::kSame);
  EXPECT_EQ(b.check(0, kRogue, true), V::kOther);
  EXPECT_EQ(b.check(0, SenderId{}, true), V::kOther);
}

// The monitor's view of the joins: a nonce names the process that used it
// first, and a flood of joins is forgotten oldest first.
TEST(JoinAskersTest, TheFirstProcessToUseANonceKeepsItAndTheTableIsBounded) {
  JoinAskers a;
  a.note(42, kRobot);
  a.note(42, kRogue);  // a copy of a sniffed nonce
  EXPECT_EQ(a.sender(42), kRobot);
  EXPECT_EQ(a.sender(43), SenderId{});
  for (uint64_t n = 1000; n < 1000 + JoinAskers::kMax; ++n) a.note(n, kRogue);
  EXPECT_EQ(a.size(), JoinAskers::kMax);
  EXPECT_EQ(a.sender(42), SenderId{});  // the oldest, forgotten
  EXPECT_EQ(a.sender(1000 + JoinAskers::kMax - 1), kRogue);
}

// A restarted robot's join can reach the monitor after the world's grant
// of it (CI, sanitized build: every report of the restarted robot was
// refused as from the crashed one). The grant names nobody yet; the join,
// when it comes, names the robot to bind.
TEST(JoinAskersTest, AGrantThatOvertakesItsJoinBindsWhenTheJoinComes) {
  JoinAskers a;
  EXPECT_EQ(a.note(5, kRobot), JoinAskers::kNoRobot);  // join first: no grant yet
  EXPECT_EQ(a.grant(5, 6), kRobot);
  EXPECT_EQ(a.grant(9, 6), SenderId{});              // the restart's grant first
  EXPECT_EQ(a.note(9, kRestarted), 6u);
  EXPECT_EQ(a.note(9, kRogue), JoinAskers::kNoRobot);  // a copy of its nonce: nothing
  EXPECT_EQ(a.sender(9), kRestarted);
  EXPECT_EQ(a.note(11, SenderId{}), JoinAskers::kNoRobot);
  EXPECT_EQ(a.size(), 2u);  // an unknown sender is not kept
}

// A robot's current incarnation is its process's: another process that
// copies it is refused; a new incarnation is a restarted robot, from
// whichever process (and so are the old one's numbers again).
TEST(IncarnationOwnersTest, AnIncarnationIsItsProcesssAndANewOneIsARestart) {
  IncarnationOwners owners(3);
  const SenderId a{1, 1}, b{2, 2}, unknown{};
  EXPECT_TRUE(owners.check(1, 77, a));
  EXPECT_TRUE(owners.check(1, 77, a));
  EXPECT_FALSE(owners.check(1, 77, b));  // a copy of robot 1's incarnation
  EXPECT_TRUE(owners.check(1, 77, a));   // the honest one stays
  EXPECT_TRUE(owners.check(2, 77, b));   // another robot's, the same number
  EXPECT_TRUE(owners.check(1, 78, b));   // robot 1 restarted in process b
  EXPECT_FALSE(owners.check(1, 78, a));  // a copy of the new one
  EXPECT_TRUE(owners.check(1, 77, a));   // a's numbers again: taken (see the header)
  EXPECT_FALSE(owners.check(1, 77, b));
  EXPECT_TRUE(owners.check(1, 78, unknown));  // a writer already gone: not judged
  EXPECT_TRUE(owners.check(3, 78, b));        // out of range: the codec refuses it
  EXPECT_TRUE(owners.check(3, 78, a));
}

}  // namespace
}  // namespace swarm
