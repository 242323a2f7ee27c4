#include "launch/one_process.h"

#include <gtest/gtest.h>

#include "checkpoint.pb.h"
#include "small_swarm.h"

namespace swarm::launch {
namespace {

TEST(OneProcessSwarmTest, SameSeedIsBitIdenticalAndAnotherSeedDiffers) {
  OneProcessSwarm a(small_setup(5), nullptr);
  OneProcessSwarm b(small_setup(5), nullptr);
  OneProcessSwarm c(small_setup(6), nullptr);
  run(a, 20000);
  run(b, 20000);
  run(c, 20000);
  a.finish();
  b.finish();
  EXPECT_EQ(a.state_hash(), b.state_hash());
  EXPECT_NE(a.state_hash(), c.state_hash());
  ASSERT_EQ(a.monitor().metrics().samples().size(), 20u);
  for (size_t i = 0; i < 20; ++i) {
    EXPECT_EQ(a.monitor().metrics().samples()[i].fitness_w,
              b.monitor().metrics().samples()[i].fitness_w);
  }
  EXPECT_GT(a.monitor().metrics().evaluations(), 0u);
}

TEST(OneProcessSwarmTest, GossipFillsCaches) {
  OneProcessSwarm s(small_setup(3), nullptr);
  run(s, 5000);
  for (size_t i = 0; i < s.robot_count(); ++i) {
    // 10 robots: each can know the 9 others (cache size 20 > 9).
    EXPECT_EQ(s.robot(i).cache_fill(), 9u) << "robot " << i;
  }
}

// docs/design.md, "Wire checks": an honest swarm never rejects its own genomes. A long run of
// short evaluations (tau 50, children only: the lineages that mutate most)
// counts zero rejections and zero dropped items for every reason, in both
// gene-space modes. (Floor-only runs used to pass newscast's fixed 1e6 gene
// limit after ~4M ticks of the default run.)
TEST(OneProcessSwarmTest, AnHonestSwarmRejectsNothingInAMillionTicks) {
  for (const char* bounds : {"FLOOR_ONLY", "BOUNDED"}) {
    OneProcessSwarm s(small_setup(9,
                                  std::string("tau { fixed: 50 }\n"
                                              "evolution { rho: 0 bounds: ") +
                                      bounds + " }\n",
                                  20),
                      nullptr);
    run(s, 1'000'000);
    uint64_t merged = 0;
    for (size_t i = 0; i < s.robot_count(); ++i) {
      const robot::NewscastStats& st = s.robot(i).newscast_stats();
      for (int r = 0; r < robot::kRejectCount; ++r) {
        EXPECT_EQ(st.rejected[r], 0u) << bounds << " robot " << i << ": "
                                      << robot::reject_name(static_cast<robot::Reject>(r));
      }
      merged += st.items_merged;
    }
    EXPECT_GT(merged, 20u * 1000);  // gossip did flow
    // The monitor's report checks (as over DDS) refuse no honest report.
    EXPECT_EQ(s.monitor().counters().implausible, 0u) << bounds;
    EXPECT_GT(s.monitor().counters().reports, 20u * 9000) << bounds;
    EXPECT_GT(s.robot(0).children_made(), 9000u);
  }
}

TEST(OneProcessSwarmTest, GossipOffLeavesCachesEmpty) {
  OneProcessSwarm s(small_setup(3, "newscast { enabled: false }\n"), nullptr);
  run(s, 2000);
  for (size_t i = 0; i < s.robot_count(); ++i) EXPECT_EQ(s.robot(i).cache_fill(), 0u);
}

// The overlay newscast builds: one strongly connected component without
// faults; a partition into two groups splits it while on (no cache keeps an
// item from across the split longer than max_item_age), and it is one
// component again within a few exchange periods after it heals. It heals
// here because 5 robots a group cannot fill a cache of 20, so every robot
// keeps contacting its seed peers (every id); at 50 robots the caches fill
// within a group and the split stays (docs/robustness.md).
TEST(OneProcessSwarmTest, APartitionSplitsTheOverlayAndItHeals) {
  // 10 robots, sample every 1000 ticks; partition [6000, 12000).
  const auto setup = small_setup(
      3, "radio { partition { groups: 2 from_tick: 6000 to_tick: 12000 } }\n");
  OneProcessSwarm s(setup, nullptr);
  run(s, 20000);
  s.finish();
  const auto& samples = s.monitor().metrics().samples();
  ASSERT_EQ(samples.size(), 20u);
  auto at = [&](uint64_t tick) { return samples[tick / 1000 - 1]; };
  EXPECT_EQ(at(5000).overlay_components, 1u);
  EXPECT_EQ(at(5000).overlay_largest, 10u);
  EXPECT_GE(at(5000).overlay_min_in_degree, 1u);
  // The items from across the split age out (max_item_age 3000): split.
  EXPECT_EQ(at(11000).overlay_components, 2u);
  EXPECT_EQ(at(11000).overlay_largest, 5u);
  // Healed within 10 exchange periods (period 100 ticks): twice the largest
  // of 20 seeds (bench/robustness/heal_bound.sh, docs/robustness.md).
  EXPECT_EQ(at(13000).overlay_components, 1u);
  EXPECT_EQ(at(15000).overlay_components, 1u);
  EXPECT_EQ(at(20000).overlay_components, 1u);
  EXPECT_GT(at(20000).mean_item_age, 0.0);
  EXPECT_GT(s.faulty_radio()->counters().dropped_partition, 0u);
}

// Resume after a stop gives the same final state as an uninterrupted run,
// with radio faults on so that in-flight, delayed and reordered messages
// are exercised, and the checkpoint falls inside a partition.
TEST(OneProcessSwarmTest, RestoredCheckpointContinuesBitIdentically) {
  const auto setup = small_setup(11,
                                 "radio { loss: 0.2 delay: 3 duplicate: 0.05 reorder: 0.2 "
                                 "reorder_max_ticks: 4 partition { from_tick: 5000 to_tick: "
                                 "12000 } }\n");
  OneProcessSwarm whole(setup, nullptr);
  run(whole, 20000);

  OneProcessSwarm first(setup, nullptr);
  run(first, 8123);
  proto::Checkpoint cp;
  first.save(&cp);
  std::string bytes;
  ASSERT_TRUE(cp.SerializeToString(&bytes));
  proto::Checkpoint parsed;
  ASSERT_TRUE(parsed.ParseFromString(bytes));

  OneProcessSwarm resumed(setup, nullptr);
  ASSERT_EQ(resumed.restore(parsed), "");
  EXPECT_EQ(resumed.tick(), 8123u);
  EXPECT_EQ(resumed.state_hash(), first.state_hash());
  run(resumed, 20000 - 8123);
  EXPECT_EQ(resumed.state_hash(), whole.state_hash());
  const auto& a = whole.monitor().metrics().samples();
  const auto& b = resumed.monitor().metrics().samples();
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].fitness_w, b[i].fitness_w) << i;
  ASSERT_NE(whole.faulty_radio(), nullptr);
  const FaultCounters& cw = whole.faulty_radio()->counters();
  const FaultCounters& cr = resumed.faulty_radio()->counters();
  EXPECT_EQ(cw.delivered, cr.delivered);
  EXPECT_EQ(cw.reordered, cr.reordered);
  EXPECT_EQ(cw.dropped_partition, cr.dropped_partition);
  EXPECT_GT(cw.reordered, 0u);
  EXPECT_GT(cw.dropped_partition, 0u);
}

TEST(OneProcessSwarmTest, RestoreRefusesAnotherRobotCount) {
  OneProcessSwarm a(small_setup(1), nullptr);
  proto::Checkpoint cp;
  a.save(&cp);
  OneProcessSwarm b(small_setup(1, "", 12), nullptr);
  EXPECT_NE(b.restore(cp), "");
}

}  // namespace
}  // namespace swarm::launch

namespace swarm::launch {
namespace {

// Evolution works end to end: under the self-adaptive setting the swarm's
// smoothed fitness rises well above its early level. Measured (20 robots,
// season 2, W = 100k): F_W at 50k ticks was 0.053 / 0.045 / 0.014 for seeds
// 1 / 2 / 3 and the plateau by 300k ticks 0.275 / 0.117 / 0.126, a ratio of
// the means of 4.6. The test asks for 2.5, and for every seed to rise.
TEST(OneProcessEvolutionTest, SelfAdaptiveFitnessRisesAboveItsStartingLevel) {
  double early_sum = 0.0, plateau_sum = 0.0;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    experiment::ExperimentFile f;
    ASSERT_TRUE(f.parse("robots: 20\nticks: 300000\nseasons: [2]\nseed: " + std::to_string(seed) +
                            "\ntau { self_adaptive {} }\n",
                        "test")
                    .empty());
    experiment::Setup s;
    ASSERT_TRUE(experiment::make_setup(f, &s).empty());
    OneProcessSwarm swarm(s, nullptr);
    for (uint64_t t = 0; t < s.ticks; ++t) swarm.step();
    swarm.finish();
    const auto& samples = swarm.monitor().metrics().samples();
    ASSERT_EQ(samples.size(), 30u);
    const double early = samples[4].fitness_w;  // T = 50,000
    const double plateau = swarm.monitor().metrics().overall(s.ticks).plateau;
    EXPECT_GT(plateau, early) << "seed " << seed;
    early_sum += early;
    plateau_sum += plateau;
  }
  EXPECT_GT(plateau_sum, 2.5 * early_sum);
}

}  // namespace
}  // namespace swarm::launch
