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

}  // namespace
}  // namespace swarm::inspect
