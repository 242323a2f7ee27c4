#include "inspect/sample_json.h"

#include <gtest/gtest.h>

namespace swarm::inspect {
namespace {

TEST(SampleJsonTest, PickFollowsDottedPathsThroughObjectsAndArrays) {
  const Json j = Json::parse(R"({"a":{"b":[10,{"c":"x"}]},"n":3})");
  EXPECT_EQ(pick(j, "n"), 3);
  EXPECT_EQ(pick(j, "a.b.0"), 10);
  EXPECT_EQ(pick(j, "a.b.1.c"), "x");
  EXPECT_TRUE(pick(j, "a.b.2").is_null());
  EXPECT_TRUE(pick(j, "a.z").is_null());
  EXPECT_TRUE(pick(j, "n.x").is_null());
  EXPECT_TRUE(pick(j, "a.b.one").is_null());
}

TEST(SampleJsonTest, FlattenKeepsNumberArraysWhole) {
  Frame f;
  f.tick = 7;
  f.sensors.resize(2);
  f.plants_eaten = {0, 1};
  const auto cells = flatten(to_json(f));
  ASSERT_EQ(cells.size(), 6u);  // tick, season, robots, sensors.0, sensors.1, plants_eaten
  EXPECT_EQ(cells[0].first, "tick");
  EXPECT_EQ(cells[3].first, "sensors.0");
  EXPECT_EQ(cells[5].first, "plants_eaten");
  EXPECT_EQ(text_of(cells[5].second), "[0,1]");
}

TEST(SampleJsonTest, GossipShowsGenesOnlyWhenAsked) {
  GossipMessage m;
  m.sender = 1;
  m.destination = 2;
  m.sent_tick = 100;
  m.items.push_back(CacheItem{4, 90, Population({GenomeRecord{5, 0, 0, 5, {0.5, 0.25}, 1.5, 2}})});
  const Json without = gossip_json(m, 9, 3, 0, false);
  EXPECT_EQ(without["items"][0]["age"], 10);
  EXPECT_EQ(without["items"][0]["genomes"][0]["id"], 5);
  EXPECT_FALSE(without["items"][0]["genomes"][0].contains("genes"));
  const Json with = gossip_json(m, 9, 3, 0, true);
  EXPECT_EQ(with["items"][0]["genomes"][0]["genes"].size(), 2u);
  EXPECT_EQ(with["seq"], 3);
}

TEST(SampleJsonTest, CsvCellsAreQuotedOnlyWhenNeeded) {
  EXPECT_EQ(csv_cell("abc"), "abc");
  EXPECT_EQ(csv_cell("[1,2]"), "\"[1,2]\"");
  EXPECT_EQ(csv_cell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_cell("a,\"b\""), "\"a,\"\"b\"\"\"");
}

}  // namespace
}  // namespace swarm::inspect
