// The overlay's graph measures on hand-made graphs.
#include "monitor/overlay.h"

#include <gtest/gtest.h>

namespace swarm::monitor {
namespace {

TEST(OverlayTest, ARingIsOneComponent) {
  const auto s = overlay_stats({{1}, {2}, {3}, {0}});
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(s.largest, 4u);
  EXPECT_EQ(s.min_in_degree, 1u);
}

TEST(OverlayTest, AChainIsAsManyComponentsAsRobots) {
  // 0 knows 1 knows 2: nobody can reach back.
  const auto s = overlay_stats({{1}, {2}, {}});
  EXPECT_EQ(s.components, 3u);
  EXPECT_EQ(s.largest, 1u);
  EXPECT_EQ(s.min_in_degree, 0u);
}

TEST(OverlayTest, TwoHalvesThatDoNotKnowEachOther) {
  const auto s = overlay_stats({{1, 2}, {0, 2}, {0, 1}, {4, 5}, {3, 5}, {3, 4}});
  EXPECT_EQ(s.components, 2u);
  EXPECT_EQ(s.largest, 3u);
  EXPECT_EQ(s.min_in_degree, 2u);
}

TEST(OverlayTest, OneWayBridgeKeepsThemApart) {
  // 2 knows 3, but nothing in {3, 4} knows {0, 1, 2}.
  const auto s = overlay_stats({{1}, {2}, {0, 3}, {4}, {3}});
  EXPECT_EQ(s.components, 2u);
  EXPECT_EQ(s.largest, 3u);
}

TEST(OverlayTest, NonsenseIdsAndSelfAreIgnored) {
  const auto s = overlay_stats({{0, 1, 99}, {0, 1}});
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(s.min_in_degree, 1u);
  EXPECT_EQ(overlay_stats({}).components, 0u);
}

TEST(OverlayTest, ALongChainDoesNotOverflowTheStack) {
  std::vector<std::vector<uint32_t>> peers(100000);
  for (uint32_t i = 0; i + 1 < peers.size(); ++i) peers[i] = {i + 1};
  peers.back() = {0};
  const auto s = overlay_stats(peers);
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(s.largest, 100000u);
}

}  // namespace
}  // namespace swarm::monitor
