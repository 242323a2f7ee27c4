#include "robot_node/world_watch.h"

#include <gtest/gtest.h>

namespace swarm::robot {
namespace {

using V = WorldWatch::Verdict;

TEST(WorldWatchTest, AMatchedWorldThatHasNotStartedIsWaitedFor) {
  WorldWatch w(100, 2.0, 0.0);
  for (double t = 0.5; t < 60.0; t += 0.5) ASSERT_EQ(w.observe(0, true, t), V::kRunning) << t;
  // Its writer gone before any frame: silent for the idle bound, then gone.
  EXPECT_EQ(w.observe(0, false, 61.0), V::kRunning);
  EXPECT_EQ(w.observe(0, false, 62.6), V::kWorldGone);
}

TEST(WorldWatchTest, NoWorldAtAllIsGoneAfterTheIdleBound) {
  WorldWatch w(100, 2.0, 0.0);
  EXPECT_EQ(w.observe(0, false, 1.5), V::kRunning);
  EXPECT_EQ(w.observe(0, false, 2.5), V::kWorldGone);
}

TEST(WorldWatchTest, FramesKeepItRunningAndSilenceMidRunIsAFault) {
  WorldWatch w(100, 2.0, 0.0);
  EXPECT_EQ(w.observe(10, true, 1.0), V::kRunning);
  EXPECT_EQ(w.observe(50, true, 2.5), V::kRunning);
  EXPECT_EQ(w.observe(50, true, 4.0), V::kRunning);
  // Matched but frozen: silence still means gone.
  EXPECT_EQ(w.observe(50, true, 4.6), V::kWorldGone);
}

TEST(WorldWatchTest, AfterTheLastTickTheWorldMayLeaveWithoutItsFinalStatus) {
  WorldWatch gone(100, 2.0, 0.0);
  EXPECT_EQ(gone.observe(100, true, 1.0), V::kRunning);  // the final status may still come
  EXPECT_EQ(gone.observe(100, false, 1.5), V::kLastTickAnswered);
  WorldWatch silent(100, 2.0, 0.0);
  EXPECT_EQ(silent.observe(100, true, 1.0), V::kRunning);
  EXPECT_EQ(silent.observe(100, true, 3.5), V::kLastTickAnswered);
  // One tick short, the same silence is a fault.
  WorldWatch short_run(100, 2.0, 0.0);
  EXPECT_EQ(short_run.observe(99, true, 1.0), V::kRunning);
  EXPECT_EQ(short_run.observe(99, false, 3.5), V::kWorldGone);
}

}  // namespace
}  // namespace swarm::robot
