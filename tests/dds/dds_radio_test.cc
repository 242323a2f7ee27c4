#include "dds/dds_radio.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

#include "core/run_partition.h"
#include "dds/wire_gossip.h"
#include "dds_test_util.h"
#include "swarm_dds.h"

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

RadioDef def_for(uint32_t domain, GossipWriters writers = GossipWriters::kAll) {
  RadioDef d;
  d.domain = domain;
  d.writers = writers;
  return d;
}

// A message addressed to robot 1 reaches robot 1 and nobody else, intact,
// however the radio addresses it.
class AddressingTest : public ::testing::TestWithParam<std::pair<GossipWriters, uint32_t>> {};

TEST_P(AddressingTest, AddressedMessageReachesOnlyItsDestination) {
  const auto [writers, domain] = GetParam();
  RadioDef d = def_for(domain, writers);
  d.peers = {0, 1, 2};
  d.groups = 2;  // {0, 2} and {1}
  DdsRadio r0(0, d), r1(1, d), r2(2, d);
  for (DdsRadio* r : {&r0, &r1, &r2}) {
    ASSERT_TRUE(eventually([] { std::this_thread::yield(); }, [&] { return r->ready(); }))
        << to_string(writers);
  }
  // Robot 1 writes to robot 2: in groups into group.0, which robot 0's
  // reader shares, so only the filter keeps robot 0 from taking it.
  std::vector<GossipMessage> got0, got2;
  uint64_t id = 0;
  // Best-effort and the writer may be made on first use: repeat until matched.
  ASSERT_TRUE(eventually(
      [&] {
        r1.send(message(1, 2, ++id), 5);
        r0.receive(0, 6, got0);
        r2.receive(2, 6, got2);
        std::this_thread::yield();
      },
      [&] { return got2.size() >= 5; }));  // robot 0 had as many chances to take one
  r0.receive(0, 6, got0);
  EXPECT_TRUE(got0.empty());
  const GossipMessage& m = got2.front();
  EXPECT_EQ(m.sender, 1u);
  EXPECT_EQ(m.destination, 2u);
  ASSERT_EQ(m.items.size(), 1u);
  EXPECT_EQ(m.items[0].population[0].genes.size(), 85u);
  EXPECT_EQ(m.items[0].population[0].fitness, 1.5);
  // What is foreign never reaches robot 0's reader: not taken, not dropped.
  EXPECT_EQ(r0.counters().received, 0u);
  EXPECT_EQ(r0.counters().dropped_foreign, 0u);
  EXPECT_EQ(r2.counters().dropped_foreign, 0u);
  // Robot 1's writers: kAll one per peer at start; kCache the one it used;
  // kGroups one for group 0 (its own group holds only itself).
  EXPECT_EQ(r1.counters().writers_made, writers == GossipWriters::kAll ? 2u : 1u);
}

INSTANTIATE_TEST_SUITE_P(Writers, AddressingTest,
                         ::testing::Values(std::pair{GossipWriters::kAll, 160u},
                                           std::pair{GossipWriters::kCache, 176u},
                                           std::pair{GossipWriters::kGroups, 178u}),
                         [](const auto& info) { return std::string(to_string(info.param.first)); });

// Each sender writes in a partition of its own (under DDS Security all its
// certificate may write in): a message that robot 1's radio sends as robot
// 2 is dropped and counted, robot 1's own passes.
TEST(DdsRadioTest, ARadioSendsAsItsOwnRobotOnly) {
  RadioDef d = def_for(169);
  d.peers = {0, 1};
  DdsRadio r0(0, d), r1(1, d);
  for (DdsRadio* r : {&r0, &r1}) ASSERT_TRUE(eventually([] { std::this_thread::yield(); }, [&] { return r->ready(); }));
  std::vector<GossipMessage> got;
  uint64_t id = 0;
  ASSERT_TRUE(eventually(
      [&] {
        r1.send(message(2, 0, ++id), 5);
        r1.send(message(1, 0, ++id), 5);
        r0.receive(0, 6, got);
        std::this_thread::yield();
      },
      [&] { return !got.empty(); }));
  for (const auto& m : got) EXPECT_EQ(m.sender, 1u);
  EXPECT_GE(r0.counters().dropped_sender, 1u);
  EXPECT_NE(to_string(r0.counters()).find(" as another robot"), std::string::npos);
}

// Robot 1's current incarnation is its process's: the same numbers from
// another process (a stranger that sniffed them, writing in robot 1's
// partition as anyone may without DDS Security) are dropped and counted.
// Raw writers, so that the test chooses the incarnation.
TEST(DdsRadioTest, ARobotsIncarnationIsBelievedFromItsProcessOnly) {
  RadioDef d = def_for(173);
  d.peers = {0, 1};
  DdsRadio r0(0, d);
  const std::string partition = from_robot(d.partition(d.group_of(0)), 1);
  struct Raw {
    Entity participant, topic, publisher, writer;
  };
  auto raw = [&] {
    Raw w;
    w.participant = create_participant(173);
    Qos tq;
    tq.best_effort();
    w.topic = create_topic(w.participant, &swarm_dds_Gossip_desc, "swarm_gossip", &tq);
    Qos pq;
    pq.partition(partition);
    w.publisher = create_publisher(w.participant, &pq);
    Qos wq;
    wq.best_effort().keep_last(8);
    w.writer = create_writer(w.publisher, w.topic, wq);
    return w;
  };
  Raw honest = raw(), stranger = raw();
  uint64_t seq = 0;
  auto send = [&](Raw& w, uint32_t incarnation, uint64_t id) {
    const GossipMessage msg = message(1, 0, id);  // the wire borrows its buffers
    WireGossip wire;
    to_wire(msg, &wire);
    wire.msg.incarnation = incarnation;
    wire.msg.seq = ++seq;
    ASSERT_GE(dds_write(w.writer.get(), &wire.msg), 0);
  };
  std::vector<GossipMessage> got;
  auto heard = [&](uint64_t id) {
    return std::any_of(got.begin(), got.end(), [id](const GossipMessage& m) { return m.exchange_id == id; });
  };
  // The honest process first (local delivery: matched at once).
  ASSERT_TRUE(eventually([&] { send(honest, 77, 1); r0.receive(0, 6, got); }, [&] { return heard(1); }));
  send(stranger, 77, 2);
  send(honest, 77, 3);
  ASSERT_TRUE(eventually([&] { r0.receive(0, 6, got); }, [&] { return heard(3); }));
  EXPECT_FALSE(heard(2));
  EXPECT_EQ(r0.counters().dropped_incarnation, 1u);
  // A new incarnation is a restarted robot, from whichever process: the
  // stranger's own is taken (only DDS Security can refuse it), and so is
  // the honest one's again; a copy of the current one still is not.
  send(stranger, 78, 4);
  ASSERT_TRUE(eventually([&] { r0.receive(0, 6, got); }, [&] { return heard(4); }));
  send(honest, 77, 5);
  send(stranger, 77, 6);
  send(honest, 77, 7);
  ASSERT_TRUE(eventually([&] { r0.receive(0, 6, got); }, [&] { return heard(7); }));
  EXPECT_TRUE(heard(5));
  EXPECT_FALSE(heard(6));
  EXPECT_EQ(r0.counters().dropped_incarnation, 2u);
  EXPECT_NE(to_string(r0.counters()).find("2 of another's incarnation"), std::string::npos);
}

// kCache keeps at most max_writers, the least recently used going first.
TEST(DdsRadioTest, CacheWritersStayWithinTheirBound) {
  RadioDef d = def_for(158, GossipWriters::kCache);
  d.max_writers = 2;
  d.peers = {0, 1, 2, 3};
  DdsRadio r0(0, d), r1(1, d), r2(2, d), r3(3, d);
  ASSERT_TRUE(eventually([] { std::this_thread::yield(); }, [&] { return r0.ready(); }));
  EXPECT_EQ(r0.counters().writers_made, 0u);
  std::vector<GossipMessage> got;
  uint64_t id = 0;
  for (uint32_t to : {1u, 2u, 1u, 3u}) {  // the second 1 reuses; 3 evicts 2
    r0.send(message(0, to, ++id), 5);
    ASSERT_TRUE(eventually([] { std::this_thread::yield(); },
                           [&] { return r0.counters().sent == id; }));
  }
  EXPECT_EQ(r0.counters().writers_made, 3u);
  EXPECT_EQ(r0.counters().writers_evicted, 1u);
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
