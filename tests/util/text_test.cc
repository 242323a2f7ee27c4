#include "util/text.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace swarm {
namespace {

TEST(FormatDurationTest, DurationsReadNaturally) {
  EXPECT_EQ(util::format_duration(41.2), "41s");
  EXPECT_EQ(util::format_duration(185), "3m05s");
  EXPECT_EQ(util::format_duration(7260), "2h01m");
}

// An ETA before the first tick divides by a rate of 0.
TEST(FormatDurationTest, NonsenseIsAQuestionMark) {
  EXPECT_EQ(util::format_duration(std::numeric_limits<double>::infinity()), "?");
  EXPECT_EQ(util::format_duration(std::nan("")), "?");
  EXPECT_EQ(util::format_duration(-1), "?");
}

TEST(ParseU64Test, OnlyWholeNumbers) {
  uint64_t v = 0;
  EXPECT_TRUE(util::parse_u64("42", &v));
  EXPECT_EQ(v, 42u);
  EXPECT_FALSE(util::parse_u64("", &v));
  EXPECT_FALSE(util::parse_u64("12x", &v));
  EXPECT_FALSE(util::parse_u64("-1", &v));
  EXPECT_FALSE(util::parse_u64("99999999999999999999999", &v));
}

TEST(TextTest, EveryExitStatusSaysWhatItMeans) {
  EXPECT_EQ(util::exit_meaning(0), "exit 0 (done)");
  EXPECT_EQ(util::exit_meaning(1), "exit 1 (failed)");
  EXPECT_EQ(util::exit_meaning(2), "exit 2 (bad input)");
  EXPECT_EQ(util::exit_meaning(130), "exit 130 (stopped)");
}

}  // namespace
}  // namespace swarm
