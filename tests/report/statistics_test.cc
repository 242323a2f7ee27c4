#include "report/statistics.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace swarm::report {
namespace {

TEST(ReportStatsTest, StudentTTableThenNormal) {
  EXPECT_DOUBLE_EQ(student_t975(1), 12.706);
  EXPECT_DOUBLE_EQ(student_t975(4), 2.776);
  EXPECT_DOUBLE_EQ(student_t975(29), 2.045);
  EXPECT_DOUBLE_EQ(student_t975(30), 2.042);
  EXPECT_DOUBLE_EQ(student_t975(31), 1.96);
}

TEST(ReportStatsTest, MeanAndConfidenceIntervalMatchHandComputation) {
  // 1,2,3,4: mean 2.5, sd = sqrt(5/3) = 1.2909944, t(3) = 3.182,
  // half-width = 3.182 * 1.2909944 / 2 = 2.0539721.
  const MeanCi m = mean_ci({1, 2, 3, 4});
  EXPECT_EQ(m.n, 4);
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_NEAR(m.sd, 1.2909944, 1e-7);
  EXPECT_NEAR(m.half_width, 2.0539721, 1e-6);
  EXPECT_TRUE(m.has_ci());
  const MeanCi one = mean_ci({7});
  EXPECT_EQ(one.n, 1);
  EXPECT_DOUBLE_EQ(one.mean, 7);
  EXPECT_FALSE(one.has_ci());
  EXPECT_DOUBLE_EQ(one.half_width, 0);
  EXPECT_EQ(mean_ci({}).n, 0);
}

TEST(ReportStatsTest, AggregateKeepsOnlyTicksAllSeedsShare) {
  const Series a{{10, 20, 30}, {1, 2, 3}};
  const Series b{{10, 20}, {3, 4}};  // an incomplete seed
  const Band band = aggregate({a, b});
  EXPECT_EQ(band.n, 2);
  EXPECT_EQ(band.ticks, (std::vector<uint64_t>{10, 20}));
  EXPECT_EQ(band.mean, (std::vector<double>{2, 3}));
  // {1,3}: sd = sqrt(2); half-width = 12.706 * sqrt(2) / sqrt(2) = 12.706.
  EXPECT_NEAR(band.half_width[0], 12.706, 1e-9);
  // A seed with a gap: the tick it misses is dropped for everyone.
  const Series c{{10, 30}, {5, 6}};
  EXPECT_EQ(aggregate({a, c}).ticks, (std::vector<uint64_t>{10, 30}));
  EXPECT_TRUE(aggregate({a, Series{}}).ticks.empty());
  EXPECT_EQ(aggregate({a}).ticks.size(), 3u);
}

}  // namespace
}  // namespace swarm::report
