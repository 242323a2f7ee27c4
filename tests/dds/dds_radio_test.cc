#include "common/dds_radio.h"

#include <gtest/gtest.h>

#include "dds_test_util.h"

namespace swarm::dds {
namespace {

using testing::eventually;

GossipMessage message(uint32_t from, uint32_t to, uint64_t id) {
  GossipMessage m;
  m.kind = GossipKind::kRequest;
  m.sender = from;
  m.destination = to;
  m.exchange_id = id;
  m.sent_tick = 5;
  GenomeRecord g;
  g.id = 77;
  g.genes.assign(85, 0.5);
  g.fitness = 1.5;
  g.evaluations = 2;
  m.items.push_back(CacheItem{from, 5, Population(std::vector<GenomeRecord>{g})});
  return m;
}

RadioDef def_for(uint32_t domain) {
  RadioDef d;
  d.domain = domain;
  return d;
}

// A message addressed to robot 1 reaches robot 1 and nobody else, intact.
TEST(DdsRadioTest, AddressedMessageReachesOnlyItsDestination) {
  DdsRadio r0(0, def_for(160)), r1(1, def_for(160)), r2(2, def_for(160));
  std::vector<GossipMessage> got1, got2;
  uint64_t id = 0;
  // Best-effort and the writer is made on first use: repeat until matched.
  ASSERT_TRUE(eventually(
      [&] {
        r0.send(message(0, 1, ++id), 5);
        r1.receive(1, 6, got1);
        r2.receive(2, 6, got2);
        std::this_thread::yield();
      },
      [&] { return !got1.empty(); }));
  r2.receive(2, 6, got2);
  EXPECT_TRUE(got2.empty());
  const GossipMessage& m = got1.front();
  EXPECT_EQ(m.sender, 0u);
  EXPECT_EQ(m.destination, 1u);
  ASSERT_EQ(m.items.size(), 1u);
  EXPECT_EQ(m.items[0].population[0].genes.size(), 85u);
  EXPECT_EQ(m.items[0].population[0].fitness, 1.5);
  EXPECT_EQ(r1.counters().dropped_foreign, 0u);
}

// Every radio learns of the swarm's N x (N - 1) gossip writers (its own
// included), each counted once however often it looks.
TEST(DdsRadioTest, CountsEveryGossipWriterOfTheSwarmOnce) {
  RadioDef d = def_for(164);
  d.peers = {0, 1, 2};
  DdsRadio r0(0, d), r1(1, d), r2(2, d);
  DdsRadio* radios[] = {&r0, &r1, &r2};
  for (DdsRadio* r : radios) {
    ASSERT_TRUE(eventually([] { std::this_thread::yield(); },
                           [&] { return r->gossip_writers_known() >= 6; }));
  }
  for (DdsRadio* r : radios) {
    EXPECT_EQ(r->gossip_writers_known(), 6u);
    r->stop_counting();
    EXPECT_EQ(r->gossip_writers_known(), 6u);
  }
}

TEST(DdsRadioTest, OversizedCacheIsDroppedAtDecode) {
  RadioDef d = def_for(162);
  d.limits.max_items = 4;
  DdsRadio r0(0, def_for(162)), r1(1, d);
  GossipMessage big = message(0, 1, 1);
  for (uint32_t i = 2; i < 10; ++i) big.items.push_back(CacheItem{i, 5, {}});
  std::vector<GossipMessage> got;
  ASSERT_TRUE(eventually(
      [&] {
        r0.send(big, 5);
        r1.receive(1, 6, got);
        std::this_thread::yield();
      },
      [&] { return r1.counters().dropped_decode > 0; }));
  EXPECT_TRUE(got.empty());
}

}  // namespace
}  // namespace swarm::dds
