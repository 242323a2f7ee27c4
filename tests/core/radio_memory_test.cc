#include "core/radio_memory.h"

#include <gtest/gtest.h>

#include <vector>

namespace swarm {
namespace {

GossipMessage msg(uint32_t from, uint32_t to, uint64_t exchange_id) {
  GossipMessage m;
  m.sender = from;
  m.destination = to;
  m.exchange_id = exchange_id;
  return m;
}

std::vector<uint64_t> ids(const std::vector<GossipMessage>& v) {
  std::vector<uint64_t> out;
  for (const auto& m : v) out.push_back(m.exchange_id);
  return out;
}

TEST(InMemoryRadioTest, MessageIsReceivableFromTheNextTickOn) {
  InMemoryRadio radio;
  radio.send(msg(1, 2, 7), 10);
  std::vector<GossipMessage> got;
  radio.receive(2, 10, got);
  EXPECT_TRUE(got.empty());
  radio.receive(2, 11, got);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], msg(1, 2, 7));
  got.clear();
  radio.receive(2, 12, got);  // forgotten once received
  EXPECT_TRUE(got.empty());
  EXPECT_EQ(radio.in_flight(), 0u);
}

TEST(InMemoryRadioTest, OnlyTheDestinationReceives) {
  InMemoryRadio radio;
  radio.send(msg(1, 2, 7), 0);
  std::vector<GossipMessage> got;
  radio.receive(3, 5, got);
  radio.receive(1, 5, got);
  EXPECT_TRUE(got.empty());
  radio.receive(2, 5, got);
  EXPECT_EQ(got.size(), 1u);
}

TEST(InMemoryRadioTest, DeliveryOrderDoesNotDependOnSendOrderWithinATick) {
  InMemoryRadio a, b;
  a.send(msg(3, 0, 30), 5);
  a.send(msg(1, 0, 10), 5);
  a.send(msg(1, 0, 11), 5);
  b.send(msg(1, 0, 10), 5);
  b.send(msg(1, 0, 11), 5);
  b.send(msg(3, 0, 30), 5);
  std::vector<GossipMessage> ga, gb;
  a.receive(0, 6, ga);
  b.receive(0, 6, gb);
  EXPECT_EQ(ids(ga), (std::vector<uint64_t>{10, 11, 30}));
  EXPECT_EQ(ids(ga), ids(gb));
}

TEST(InMemoryRadioTest, EarlierTicksComeFirstAndEachPairIsFifo) {
  InMemoryRadio radio;
  radio.send(msg(9, 0, 1), 3);
  radio.send(msg(2, 0, 2), 4);
  radio.send(msg(9, 0, 3), 4);
  radio.send(msg(2, 0, 4), 4);
  radio.send(msg(2, 0, 5), 8);  // not ready at 6
  std::vector<GossipMessage> got;
  radio.receive(0, 6, got);
  EXPECT_EQ(ids(got), (std::vector<uint64_t>{1, 2, 4, 3}));
  EXPECT_EQ(radio.in_flight(), 1u);
  got.clear();
  radio.receive(0, 9, got);
  EXPECT_EQ(ids(got), (std::vector<uint64_t>{5}));
}

}  // namespace
}  // namespace swarm
