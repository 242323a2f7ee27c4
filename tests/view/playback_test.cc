// A replay's position: speed in frames per second of wall time, steps and
// seeks clamped to the file, the end pausing, play at the end restarting.
#include "view/playback.h"

#include <gtest/gtest.h>

namespace swarm::view {
namespace {

TEST(PlaybackTest, OneXShowsTenFramesASecondAndSpeedScalesIt) {
  Playback p(1000);
  EXPECT_TRUE(p.playing());
  EXPECT_TRUE(p.advance(1.0));
  EXPECT_EQ(p.index(), 10u);
  ASSERT_TRUE(p.set_speed(64));
  p.advance(0.5);
  EXPECT_EQ(p.index(), 330u);
  ASSERT_TRUE(p.set_speed(0.25));
  EXPECT_FALSE(p.advance(0.3));  // 0.75 of a frame: still the same
  EXPECT_TRUE(p.advance(0.1));
  EXPECT_EQ(p.index(), 331u);
}

TEST(PlaybackTest, SpeedsOutsideQuarterTo64AreRefused) {
  Playback p(10);
  EXPECT_FALSE(p.set_speed(0.2));
  EXPECT_FALSE(p.set_speed(65));
  EXPECT_FALSE(p.set_speed(0.0 / 0.0));
  EXPECT_DOUBLE_EQ(p.speed(), 1);
}

TEST(PlaybackTest, StepPausesAndStaysInTheFile) {
  Playback p(5);
  p.step(1);
  EXPECT_FALSE(p.playing());
  EXPECT_EQ(p.index(), 1u);
  EXPECT_FALSE(p.advance(10));  // paused: time changes nothing
  p.step(-3);
  EXPECT_EQ(p.index(), 0u);
  p.step(100);
  EXPECT_EQ(p.index(), 4u);
  p.seek(2);
  EXPECT_EQ(p.index(), 2u);
  p.seek(99);
  EXPECT_EQ(p.index(), 4u);
}

TEST(PlaybackTest, TheEndPausesAndPlayThereStartsAgain) {
  Playback p(5);
  p.advance(100);
  EXPECT_EQ(p.index(), 4u);
  EXPECT_FALSE(p.playing());
  p.play();
  EXPECT_EQ(p.index(), 0u);
  EXPECT_TRUE(p.playing());
}

}  // namespace
}  // namespace swarm::view
