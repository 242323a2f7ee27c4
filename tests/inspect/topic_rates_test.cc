#include "inspect/topic_rates.h"

#include <gtest/gtest.h>

namespace swarm::inspect {
namespace {

TEST(TopicRatesTest, RateIntervalsAndSizes) {
  TopicRates r(0.0);
  r.on_sample("a", 1.0, 100);
  r.on_sample("a", 1.5, 300);
  r.on_sample("a", 2.5, 200);
  r.on_sample("other", 3.0, 10);
  const auto rows = r.rows(4.0, {"a", "silent"});
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].topic, "a");
  EXPECT_EQ(rows[0].samples, 3u);
  EXPECT_DOUBLE_EQ(rows[0].rate_hz, 0.75);
  EXPECT_DOUBLE_EQ(rows[0].interval_min_ms, 500.0);
  EXPECT_DOUBLE_EQ(rows[0].interval_max_ms, 1000.0);
  EXPECT_NEAR(rows[0].interval_std_ms, 250.0, 1e-9);
  EXPECT_DOUBLE_EQ(rows[0].bytes_per_s, 150.0);
  EXPECT_DOUBLE_EQ(rows[0].size_mean, 200.0);
  EXPECT_EQ(rows[0].size_max, 300u);
  EXPECT_EQ(rows[1].topic, "silent");
  EXPECT_EQ(rows[1].samples, 0u);
  EXPECT_EQ(rows[2].topic, "other");
}

TEST(TopicRatesTest, ASampledTopicsRateComesFromIntervalsWithinBursts) {
  TopicRates r(0.0);
  r.set_sampled("f");
  // Burst 1: samples every 10 ms from 0.3 s (the reader took 0.3 s to match).
  for (int i = 0; i <= 70; ++i) r.on_sample("f", 0.3 + 0.01 * i, 500);
  r.pause("f");
  // Burst 2, 10 s later: every 10 ms; the 9 s gap is no interval.
  for (int i = 0; i <= 100; ++i) r.on_sample("f", 10.0 + 0.01 * i, 500);
  const auto rows = r.rows(12.0, {"f"});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_TRUE(rows[0].sampled);
  EXPECT_EQ(rows[0].bursts, 2u);
  EXPECT_EQ(rows[0].samples, 172u);
  EXPECT_NEAR(rows[0].rate_hz, 100.0, 1e-6);
  EXPECT_NEAR(rows[0].bytes_per_s, 50000.0, 1e-3);
  EXPECT_NEAR(rows[0].interval_max_ms, 10.0, 1e-6);
}

TEST(TopicRatesTest, BurstsAreTheFirstPartOfEachPeriod) {
  const Bursts b{1.0, 10.0};
  EXPECT_TRUE(b.on(0.0));
  EXPECT_TRUE(b.on(0.99));
  EXPECT_FALSE(b.on(1.0));
  EXPECT_FALSE(b.on(9.99));
  EXPECT_TRUE(b.on(10.5));
  EXPECT_TRUE(Bursts({10.0, 10.0}).on(5.0));  // always
}

}  // namespace
}  // namespace swarm::inspect
