#include "core/gossip_addressing.h"

#include <gtest/gtest.h>

namespace swarm {
namespace {

// What the inspector reads to see the gossip to robots 0..K-1.
TEST(GossipAddressingTest, PartitionsOfTheFirstReceivers) {
  using V = std::vector<std::string>;
  EXPECT_EQ(gossip_partitions(0, 0), (V{"robot.*", "group.*"}));
  EXPECT_EQ(gossip_partitions(0, 7), (V{"robot.*", "group.*"}));
  // Every sender's partition within each receiver's and group's.
  EXPECT_EQ(gossip_partitions(3, 0), (V{"robot.0.from.*", "robot.1.from.*", "robot.2.from.*"}));
  EXPECT_EQ(gossip_partitions(4, 3), (V{"robot.0.from.*", "robot.1.from.*", "robot.2.from.*", "robot.3.from.*",
                                        "group.0.from.*", "group.1.from.*", "group.2.from.*"}));
  EXPECT_EQ(gossip_partitions(2, 3), (V{"robot.0.from.*", "robot.1.from.*", "group.0.from.*", "group.1.from.*"}));
}

TEST(GossipAddressingTest, ParsesItsThreeNamesOnly) {
  GossipWriters w = GossipWriters::kAll;
  for (const char* s : {"all", "cache", "groups"}) {
    ASSERT_TRUE(parse_gossip_writers(s, &w)) << s;
    EXPECT_STREQ(to_string(w), s);
  }
  EXPECT_FALSE(parse_gossip_writers("All", &w));
  EXPECT_FALSE(parse_gossip_writers("one", &w));
  EXPECT_FALSE(parse_gossip_writers("", &w));
}

// kGroups: robot d is in group d mod G; a robot writes to every group but
// one that holds only itself, at most max_writers of them.
TEST(GossipAddressingTest, GroupsAreRobotsModuloGAndNoneIsWrittenForOneself) {
  GossipAddressing a;
  a.writers = GossipWriters::kGroups;
  a.groups = 2;
  const std::vector<uint32_t> swarm{0, 1, 2};
  EXPECT_EQ(a.group_of(0), 0u);
  EXPECT_EQ(a.group_of(1), 1u);
  EXPECT_EQ(a.group_of(2), 0u);
  EXPECT_EQ(a.partition(1), "group.1");
  // Robot 0 writes to group 1 (robot 1) and group 0 (robot 2); robot 1
  // only to group 0, its own group holding only itself.
  EXPECT_EQ(a.groups_written_by(0, swarm), (std::vector<uint32_t>{1, 0}));
  EXPECT_EQ(a.groups_written_by(1, swarm), (std::vector<uint32_t>{0}));
  EXPECT_EQ(a.endpoints_expected(swarm), 2u + 1u + 2u);
  a.max_writers = 1;
  EXPECT_EQ(a.groups_written_by(0, swarm), (std::vector<uint32_t>{1}));
}

// kAll: a writer per other robot's own partition; kCache: none made at
// start, and what it waits for is a reader per robot.
TEST(GossipAddressingTest, AllWritesToEachPeerAndCacheWaitsForTheReaders) {
  GossipAddressing a;
  a.writers = GossipWriters::kAll;
  const std::vector<uint32_t> swarm{0, 1, 2, 3};
  EXPECT_EQ(a.group_of(3), 3u);
  EXPECT_EQ(a.partition(3), "robot.3");
  EXPECT_EQ(a.groups_written_by(2, swarm), (std::vector<uint32_t>{0, 1, 3}));
  EXPECT_EQ(a.endpoints_expected(swarm), 4u * 3u);
  a.writers = GossipWriters::kCache;
  EXPECT_EQ(a.endpoints_expected(swarm), 4u);
}

}  // namespace
}  // namespace swarm
