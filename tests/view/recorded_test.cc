// A recording made into a replay: a frame per world view, with the minds
// of the robots' latest stats and their last round's gossip; a recording
// without views says what to record.
#include "view/recorded.h"

#include <gtest/gtest.h>

#include "tests/view/samples.h"
#include "tests/view/small_arena.h"

namespace swarm::view {
namespace {

using test::stats_sample;

InspectedSample view_at(uint64_t tick, int64_t ns) { return test::view_sample(tick, 0, ns); }

// Robot `robot` of two: its last evaluation's fitness, and what it sent the other so far.
InspectedSample stats_of(uint32_t robot, double fitness, uint64_t sent_to_other, int64_t ns) {
  return stats_sample(robot, {.fitness = fitness}, 1 - robot, sent_to_other, ns);
}

TEST(RecordedReplayTest, EachViewIsAFrameWithTheMindsAndGossipOfItsTime) {
  RecordedReplay r(1 << 20);
  r.add(view_at(100, 0));  // no stats yet: a frame without minds
  r.add(stats_of(0, 1.0, 4, 1));
  r.add(stats_of(1, 3.0, 2, 2));
  r.add(view_at(200, 3));
  r.add(stats_of(0, 1.0, 10, 4));
  r.add(view_at(150, 5));  // late: not a frame
  r.add(view_at(300, 6));
  const Replay replay = r.finish("rec.pb", "");
  const Timeline& t = replay.timeline;
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(replay.fault, "");
  EXPECT_EQ(replay.header.robots(), 2u);
  EXPECT_EQ(replay.header.every(), 0u);  // uneven: the world's clock
  EXPECT_EQ(replay.shape, test::small_arena().shape);
  EXPECT_TRUE(t.frame(0).minds.empty());
  EXPECT_FALSE(t.series()[0].known);
  ASSERT_EQ(t.frame(1).minds.size(), 2u);
  EXPECT_DOUBLE_EQ(t.series()[1].fitness, 2.0);
  EXPECT_EQ(t.tick(2), 300u);
  // Robot 0 sent 6 more to robot 1 between its two stats.
  bool six = false;
  for (const auto& l : t.links(2)) six = six || (l.from == 0 && l.to == 1 && l.messages == 6);
  EXPECT_TRUE(six);
}

TEST(RecordedReplayTest, ARecordingWithoutViewsSaysWhatToRecord) {
  RecordedReplay r(1 << 20);
  r.add(stats_of(0, 1.0, 4, 1));
  const Replay replay = r.finish("rec.pb", "");
  EXPECT_NE(replay.fault.find("without swarm_view samples"), std::string::npos) << replay.fault;
  EXPECT_TRUE(replay.timeline.empty());
}

}  // namespace
}  // namespace swarm::view
