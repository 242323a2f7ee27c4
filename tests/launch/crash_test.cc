// Robots killed mid-run (the experiment's crash entries): which robots the
// seed picks (core/crash_plan.h), and what a crash does in the one-process
// swarm: the killed robots stand still and go silent, their items age out
// of the others' caches, and restarted they continue from their last
// evaluation end and rejoin the overlay. Bit-identical across checkpoints.
#include "core/crash_plan.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "checkpoint.pb.h"
#include "launch/one_process.h"
#include "small_swarm.h"

namespace swarm::launch {
namespace {

TEST(CrashPlanTest, TheSeedPicksTheRobotsAndNoRobotIsKilledTwiceOver) {
  const std::vector<CrashDef> defs = {{10, 1000, 2000}, {25, 1500, 0}, {20, 2000, 3000}};
  std::vector<CrashEvent> a, b, c;
  ASSERT_EQ(plan_crashes(defs, 50, 7, &a), "");
  ASSERT_EQ(plan_crashes(defs, 50, 7, &b), "");
  ASSERT_EQ(plan_crashes(defs, 50, 8, &c), "");
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].ids, b[0].ids);
  EXPECT_NE(a[0].ids, c[0].ids);
  EXPECT_EQ(a[0].ids.size(), 10u);
  EXPECT_TRUE(std::is_sorted(a[1].ids.begin(), a[1].ids.end()));
  // The first two overlap in [1500, 2000): no robot in both. The third
  // starts when the first restarts, so it may take the first's robots,
  // never the second's (dead for good).
  for (uint32_t id : a[1].ids) {
    EXPECT_FALSE(std::binary_search(a[0].ids.begin(), a[0].ids.end(), id)) << id;
    EXPECT_FALSE(std::binary_search(a[2].ids.begin(), a[2].ids.end(), id)) << id;
  }
  EXPECT_EQ(a[2].ids.size(), 20u);
  const uint32_t r = a[0].ids[0];
  EXPECT_FALSE(down_at(a, r, 999));
  EXPECT_TRUE(down_at(a, r, 1000));
  EXPECT_TRUE(down_at(a, r, 1999));
  const bool again = std::binary_search(a[2].ids.begin(), a[2].ids.end(), r);
  EXPECT_EQ(down_at(a, r, 2000), again);
  EXPECT_FALSE(down_at(a, r, 3000));
  EXPECT_EQ(describe({5, 0, {1, 4, 9}}), "robots 1, 4 and 9 killed at tick 5, never restarted");
  EXPECT_EQ(describe({5, 8, {2}}), "robot 2 killed at tick 5, restarted at 8");
}

TEST(CrashPlanTest, MoreRobotsThanAreAliveIsRefusedNamingTheEntry) {
  std::vector<CrashEvent> plan;
  EXPECT_EQ(plan_crashes({{30, 100, 0}, {21, 200, 300}}, 50, 1, &plan),
            "crash 2 kills 21 robots, but only 20 of 50 are alive throughout its window");
  EXPECT_EQ(plan_crashes({{51, 100, 0}}, 50, 1, &plan).substr(0, 22), "crash 1 kills 51 robot");
  EXPECT_EQ(plan_crashes({{30, 100, 200}, {50, 200, 0}}, 50, 1, &plan), "");  // one after the other
}

bool in_cache(const robot::Robot& r, uint32_t id) {
  const auto& c = r.cache();
  return std::any_of(c.begin(), c.end(), [id](const CacheItem& i) { return i.robot_id == id; });
}

// 2 of 10 robots killed for [4000, 12000) (max_item_age 3000).
TEST(OneProcessCrashTest, KilledRobotsGoSilentTheirItemsAgeOutAndRestartedTheyRejoin) {
  OneProcessSwarm s(small_setup(4, "crash { robots: 2 at_tick: 4000 restart_tick: 12000 }\n"), nullptr);
  ASSERT_EQ(s.crashes().size(), 1u);
  const std::vector<uint32_t> dead = s.crashes()[0].ids;
  ASSERT_EQ(dead.size(), 2u);
  run(s, 4000);
  std::vector<uint64_t> evaluations;
  for (uint32_t id : dead) evaluations.push_back(s.robot(id).completed_evaluations());
  run(s, 1);
  const world::Pose body = s.world().poses()[dead[0]];
  run(s, 7999);  // to tick 12000, the restart still to come
  for (size_t k = 0; k < dead.size(); ++k) {
    EXPECT_TRUE(s.down(dead[k]));
    EXPECT_EQ(s.robot(dead[k]).completed_evaluations(), evaluations[k]);  // no frame came
    for (size_t i = 0; i < s.robot_count(); ++i) {
      if (!s.down(i)) {
        EXPECT_FALSE(in_cache(s.robot(i), dead[k])) << "robot " << i << " still holds " << dead[k];
      }
    }
  }
  // Its body stood still.
  EXPECT_EQ(s.world().poses()[dead[0]], body);
  run(s, 8000);
  s.finish();
  const auto& samples = s.monitor().metrics().samples();
  ASSERT_EQ(samples.size(), 20u);
  const auto at = [&](uint64_t tick) { return samples[tick / 1000 - 1]; };
  EXPECT_EQ(at(3000).robots_present, 10u);
  EXPECT_EQ(at(8000).robots_present, 8u);
  // No live robot knows the dead: the live 8 are a component without them
  // (the dead robots' last reports may still list each other).
  EXPECT_GE(at(11000).overlay_components, 2u);
  EXPECT_EQ(at(11000).overlay_largest, 8u);
  EXPECT_EQ(at(20000).robots_present, 10u);
  EXPECT_EQ(at(20000).overlay_components, 1u);
  for (uint32_t id : dead) {
    EXPECT_FALSE(s.down(id));
    EXPECT_GT(s.robot(id).completed_evaluations(), 0u);
    size_t holders = 0;
    for (size_t i = 0; i < s.robot_count(); ++i) holders += in_cache(s.robot(i), id) ? 1 : 0;
    EXPECT_GE(holders, 1u) << "robot " << id << " not back in any cache";
  }
  // The monitor saw no report it would refuse (a restarted robot's reports
  // follow its last one before the crash).
  EXPECT_EQ(s.monitor().counters().implausible, 0u);
  EXPECT_GT(s.faulty_radio()->counters().dropped_down, 0u);
}

// A restarted robot is its state at its last evaluation end before the
// crash: the evaluation it was in is lost, as for a robot_node resumed
// from its checkpoint.
TEST(OneProcessCrashTest, ARestartedRobotContinuesFromItsLastEvaluationEnd) {
  const auto setup = small_setup(4, "crash { robots: 3 at_tick: 5000 restart_tick: 9000 }\n");
  OneProcessSwarm s(setup, nullptr);
  run(s, 5000);
  std::vector<uint64_t> evaluations;
  for (uint32_t id : s.crashes()[0].ids) {
    evaluations.push_back(s.robot(id).completed_evaluations());
    EXPECT_GT(s.robot(id).evaluation_ticks(), 0u);  // mid-evaluation (almost surely)
  }
  run(s, 4001);  // the restart happens at the step of tick 9000
  size_t k = 0;
  for (uint32_t id : s.crashes()[0].ids) {
    EXPECT_EQ(s.robot(id).completed_evaluations(), evaluations[k++]);
    EXPECT_LE(s.robot(id).evaluation_ticks(), 1u);  // a fresh evaluation began
  }
}

// Resumes from checkpoints at the crash's tick, inside its window and at
// its restart's tick all end where the uninterrupted run does.
TEST(OneProcessCrashTest, CheckpointsAroundACrashContinueBitIdentically) {
  const auto setup = small_setup(4, "crash { robots: 2 at_tick: 4000 restart_tick: 12000 }\n"
                                 "crash { robots: 1 at_tick: 15000 }\n");
  OneProcessSwarm whole(setup, nullptr);
  run(whole, 20000);
  for (uint64_t at : {4000u, 8123u, 12000u, 15000u}) {
    OneProcessSwarm first(setup, nullptr);
    run(first, at);
    proto::Checkpoint cp;
    first.save(&cp);
    std::string bytes;
    ASSERT_TRUE(cp.SerializeToString(&bytes));
    proto::Checkpoint parsed;
    ASSERT_TRUE(parsed.ParseFromString(bytes));
    OneProcessSwarm resumed(setup, nullptr);
    ASSERT_EQ(resumed.restore(parsed), "") << at;
    EXPECT_EQ(resumed.state_hash(), first.state_hash()) << at;
    run(resumed, 20000 - at);
    EXPECT_EQ(resumed.state_hash(), whole.state_hash()) << "resumed at " << at;
    EXPECT_EQ(resumed.monitor().metrics().samples().back().fitness_w,
              whole.monitor().metrics().samples().back().fitness_w);
  }
}

}  // namespace
}  // namespace swarm::launch
