// GossipMessage <-> swarm_dds_Gossip (dds/wire_gossip.h), with its items and
// genomes: every field both ways, and each reason a received message is
// refused, on samples built by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "dds/wire_gossip.h"
#include "tests/dds/wire_test_util.h"
#include "tests/filled_messages.h"

namespace swarm::dds {
namespace {

using swarm::test::expect_same;
using swarm::test::filled_gossip;
using testing::point_at;
using testing::values_of;

// destination, incarnation, seq, sent_ns, kind, sender, exchange_id,
// sent_tick, items: incarnation, seq and sent_ns are the radio's to stamp
// (DdsRadio::send), not the codec's.
SWARM_EXPECT_FIELDS(swarm_dds_Gossip, 9);
SWARM_EXPECT_FIELDS(swarm_dds_CacheItem, 3);
SWARM_EXPECT_FIELDS(swarm_dds_Genome, 7);

class WireGossipTest : public ::testing::Test {
 protected:
  // The filled message as a robot's radio writes it, built apart from
  // to_wire. Every buffer is sized up front so that the sequences pointing
  // into them stay valid.
  WireGossipTest() : want_(filled_gossip()) {
    size_t genomes = 0;
    for (const CacheItem& it : want_.items) genomes += it.population.size();
    genes_.reserve(genomes);
    genomes_.reserve(genomes);
    for (const CacheItem& it : want_.items) {
      swarm_dds_CacheItem wi{};
      wi.robot_id = it.robot_id;
      wi.timestamp = it.timestamp;
      wi.population._buffer = genomes_.data() + genomes_.size();
      wi.population._length = wi.population._maximum = static_cast<uint32_t>(it.population.size());
      for (const GenomeRecord& g : it.population) {
        genes_.push_back(g.genes);
        swarm_dds_Genome wg{};
        wg.id = g.id;
        wg.parent_a = g.parent_a;
        wg.parent_b = g.parent_b;
        wg.lineage = g.lineage;
        point_at(wg.genes, genes_.back());
        wg.fitness = g.fitness;
        wg.evaluations = g.evaluations;
        genomes_.push_back(wg);
      }
      items_.push_back(wi);
    }
    w_.destination = want_.destination;
    w_.kind = static_cast<uint8_t>(want_.kind);
    w_.sender = want_.sender;
    w_.exchange_id = want_.exchange_id;
    w_.sent_tick = want_.sent_tick;
  }
  std::string decode(const GossipLimits& lim = GossipLimits{}) {
    point_at(w_.items, items_);
    return from_wire(w_, lim, &got_);
  }

  GossipMessage want_;
  std::vector<std::vector<double>> genes_;
  std::vector<swarm_dds_Genome> genomes_;
  std::vector<swarm_dds_CacheItem> items_;
  swarm_dds_Gossip w_{};
  GossipMessage got_;
};

TEST_F(WireGossipTest, EncodingFillsEveryWireFieldButTheRadiosStamps) {
  WireGossip out;
  out.msg.incarnation = 11;
  out.msg.seq = 12;
  out.msg.sent_ns = 13;
  to_wire(want_, &out);
  EXPECT_EQ(out.msg.destination, w_.destination);
  EXPECT_EQ(out.msg.kind, w_.kind);
  EXPECT_EQ(out.msg.sender, w_.sender);
  EXPECT_EQ(out.msg.exchange_id, w_.exchange_id);
  EXPECT_EQ(out.msg.sent_tick, w_.sent_tick);
  EXPECT_EQ(out.msg.incarnation, 11u);
  EXPECT_EQ(out.msg.seq, 12u);
  EXPECT_EQ(out.msg.sent_ns, 13);
  ASSERT_EQ(out.msg.items._length, items_.size());
  for (size_t i = 0; i < items_.size(); ++i) {
    SCOPED_TRACE("item " + std::to_string(i));
    const swarm_dds_CacheItem& got = out.msg.items._buffer[i];
    EXPECT_EQ(got.robot_id, items_[i].robot_id);
    EXPECT_EQ(got.timestamp, items_[i].timestamp);
    ASSERT_EQ(got.population._length, items_[i].population._length);
    for (uint32_t k = 0; k < got.population._length; ++k) {
      SCOPED_TRACE("genome " + std::to_string(k));
      const swarm_dds_Genome& g = got.population._buffer[k];
      const swarm_dds_Genome& want = items_[i].population._buffer[k];
      EXPECT_EQ(g.id, want.id);
      EXPECT_EQ(g.parent_a, want.parent_a);
      EXPECT_EQ(g.parent_b, want.parent_b);
      EXPECT_EQ(g.lineage, want.lineage);
      EXPECT_EQ(values_of(g.genes), values_of(want.genes));
      EXPECT_EQ(g.fitness, want.fitness);
      EXPECT_EQ(g.evaluations, want.evaluations);
    }
  }
}

TEST_F(WireGossipTest, AnHonestMessageIsAcceptedWithEveryField) {
  ASSERT_EQ(decode(), "");
  expect_same(got_, want_);
}

TEST_F(WireGossipTest, EveryFieldSurvivesTheRoundTrip) {
  WireGossip out;
  to_wire(want_, &out);
  GossipMessage back;
  ASSERT_EQ(from_wire(out.msg, GossipLimits{}, &back), "");
  expect_same(back, want_);
}

TEST_F(WireGossipTest, AMessageOfAnUnknownKindIsRefused) {
  w_.kind = 2;
  EXPECT_EQ(decode(), "gossip kind 2");
}

TEST_F(WireGossipTest, AMessageFromOrToNoRobotOfTheSwarmIsRefused) {
  const uint32_t n = std::max(want_.sender, want_.destination) + 1;
  EXPECT_EQ(decode(GossipLimits{64, 16, 1024, n}), "");
  w_.sender = n;
  EXPECT_EQ(decode(GossipLimits{64, 16, 1024, n}),
            "gossip from robot " + std::to_string(n) + " to robot " + std::to_string(want_.destination) +
                " in a swarm of " + std::to_string(n));
}

TEST_F(WireGossipTest, AMessageWithMoreItemsThanTheLimitIsRefused) {
  EXPECT_EQ(decode(GossipLimits{2, 16, 1024}), "");
  EXPECT_EQ(decode(GossipLimits{1, 16, 1024}), "gossip with 2 items (limit 1)");
}

TEST_F(WireGossipTest, AnItemWithALargerPopulationThanTheLimitIsRefused) {
  EXPECT_EQ(decode(GossipLimits{64, 2, 1024}), "");
  EXPECT_EQ(decode(GossipLimits{64, 1, 1024}), "gossip item population too large");
}

TEST_F(WireGossipTest, AGenomeWithMoreGenesThanTheLimitIsRefused) {
  const uint32_t genes = static_cast<uint32_t>(want_.items[0].population[0].genes.size());
  EXPECT_EQ(decode(GossipLimits{64, 16, genes}), "");
  EXPECT_EQ(decode(GossipLimits{64, 16, genes - 1}), "gossip genome with too many genes");
}

}  // namespace
}  // namespace swarm::dds
