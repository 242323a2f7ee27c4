// The side panel's curves: F_W exact against a brute-force integral of the
// step function, the ring's bound, and thinning's ends.
#include "view/series.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "tests/view/small_arena.h"

namespace swarm::view {
namespace {

// (1/len) * integral of F over [max(first, T - W), T], F stepping at each sample.
double brute(const std::vector<std::pair<uint64_t, double>>& s, size_t upto, uint64_t w) {
  const uint64_t t = s[upto].first;
  const uint64_t lo = std::max(s[0].first, t >= w ? t - w : 0);
  if (t == lo) return s[upto].second;
  double area = 0;
  for (size_t i = 0; i < upto; ++i) {
    const uint64_t a = std::max(s[i].first, lo), b = std::min(s[i + 1].first, t);
    if (b > a) area += s[i].second * double(b - a);
  }
  return area / double(t - lo);
}

TEST(FitnessWindowTest, IsTheExactMeanOfTheStepFunctionOverTheWindow) {
  std::mt19937 rng(3);
  std::vector<std::pair<uint64_t, double>> s;
  uint64_t t = 500;
  for (int i = 0; i < 400; ++i) {
    s.push_back({t, std::uniform_real_distribution<double>(0, 2)(rng)});
    t += 1 + rng() % 300;  // uneven steps, some shorter than others
  }
  FitnessWindow w(1000);
  for (size_t i = 0; i < s.size(); ++i) {
    EXPECT_NEAR(w.add(s[i].first, s[i].second), brute(s, i, 1000), 1e-9) << "sample " << i;
  }
}

TEST(FitnessWindowTest, TheFirstSampleIsItsOwnMean) {
  FitnessWindow w(100);
  EXPECT_DOUBLE_EQ(w.add(7, 0.25), 0.25);
  EXPECT_DOUBLE_EQ(w.add(107, 1.0), 0.25);  // F was 0.25 over the whole window
}

TEST(SeriesTest, APointIsTheMeanFitnessAndTauOfTheMinds) {
  const ArenaView v = test::small_arena();  // fitness 1.5 and 3, tau 64 and 2048
  SeriesPoint p;
  ASSERT_TRUE(point_of(v, &p));
  EXPECT_EQ(p.tick, 1000u);
  EXPECT_DOUBLE_EQ(p.fitness, 2.25);
  EXPECT_DOUBLE_EQ(p.mean_tau, 1056);
  ArenaView none = v;
  none.minds.clear();
  EXPECT_FALSE(point_of(none, &p));
}

TEST(SeriesTest, TheRingKeepsTheNewest) {
  SeriesRing r(3);
  for (uint64_t t = 0; t < 10; ++t) r.push({t, 0, 0, 0});
  ASSERT_EQ(r.points().size(), 3u);
  EXPECT_EQ(r.points().front().tick, 7u);
  EXPECT_EQ(r.points().back().tick, 9u);
}

TEST(SeriesTest, ThinningKeepsTheFirstAndThePointShownAndAtMostThatMany) {
  std::vector<SeriesPoint> all;
  for (uint64_t t = 0; t < 1000; ++t) all.push_back({t, 0, 0, 0});
  const auto some = thinned(all, 700, 50);
  ASSERT_EQ(some.size(), 50u);
  EXPECT_EQ(some.front().tick, 0u);
  EXPECT_EQ(some.back().tick, 700u);
  EXPECT_TRUE(std::is_sorted(some.begin(), some.end(), [](auto& a, auto& b) { return a.tick < b.tick; }));
  EXPECT_EQ(thinned(all, 9, 50).size(), 10u);  // fewer than asked: all of them
  EXPECT_TRUE(thinned({}, 0, 50).empty());
}

}  // namespace
}  // namespace swarm::view
