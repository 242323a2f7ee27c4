// Hostile and malformed gossip: every reason is counted, nothing crashes,
// nothing reaches the cache or the population.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <vector>

#include "core/radio_memory.h"
#include "robot_node/newscast.h"
#include "robot_node/robot.h"
#include "test_util.h"

namespace swarm::robot {
namespace {

using testing::valid_item;

constexpr uint32_t kMe = 5;
constexpr uint64_t kNow = 1000;

GossipMessage valid_request(uint32_t from = 7) {
  GossipMessage m;
  m.kind = GossipKind::kRequest;
  m.sender = from;
  m.destination = kMe;
  m.exchange_id = 1;
  m.sent_tick = kNow;
  m.items = {valid_item(8, kNow - 10), valid_item(from, kNow)};
  return m;
}

// A receiver whose cache already holds items about robots 1..3.
Newscast make_receiver() {
  NewscastDef def;
  def.max_robot_id = 99;
  Newscast n(kMe, def, gene_space(EvolutionDef{}), 1, {});
  GossipMessage m;
  m.kind = GossipKind::kRequest;
  m.sender = 1;
  m.destination = kMe;
  m.sent_tick = 900;
  m.items = {valid_item(2, 880), valid_item(3, 870), valid_item(1, 900)};
  std::vector<GossipMessage> out;
  n.on_message(std::move(m), 900, testing::valid_population(kMe), out);
  return n;
}

struct Case {
  const char* name;
  std::function<void(GossipMessage&)> corrupt;
  Reject reason;
};

std::vector<Case> message_cases() {
  return {
      {"wrong destination", [](GossipMessage& m) { m.destination = 6; }, Reject::kWrongDestination},
      {"from self", [](GossipMessage& m) { m.sender = kMe; }, Reject::kFromSelf},
      {"sender out of range", [](GossipMessage& m) { m.sender = 100; }, Reject::kBadSender},
      {"bad kind", [](GossipMessage& m) { m.kind = static_cast<GossipKind>(9); }, Reject::kBadKind},
      {"from the future", [](GossipMessage& m) { m.sent_tick += 1000; }, Reject::kFromFuture},
      {"huge cache",
       [](GossipMessage& m) {
         m.items.clear();
         for (uint32_t i = 10; i < 10 + 65; ++i) m.items.push_back(valid_item(i, kNow));
       },
       Reject::kTooManyItems},
      {"duplicate robot ids", [](GossipMessage& m) { m.items.push_back(valid_item(8, kNow - 1)); },
       Reject::kDuplicateItem},
      {"unsolicited reply", [](GossipMessage& m) { m.kind = GossipKind::kReply; }, Reject::kStaleReply},
  };
}

// Populations are immutable once built: corrupt a copy of the first item's
// genomes and put it back. A genome already corrupted (by an earlier
// corruption of the random-garbage test) is left alone.
using Genomes = std::vector<GenomeRecord>;
void edit(GossipMessage& m, const std::function<void(Genomes&)>& f) {
  if (m.items.empty()) return;
  Genomes genomes = m.items[0].population.genomes();
  if (genomes.size() < 2 || genomes[1].genes.size() != static_cast<size_t>(kGeneCount)) return;
  f(genomes);
  m.items[0].population = Population(std::move(genomes));
}

std::vector<Case> item_cases() {
  // Each corrupts the item about robot 8; the sender's own item stays valid.
  return {
      {"item about the receiver", [](GossipMessage& m) { m.items[0].robot_id = kMe; },
       Reject::kItemAboutSelf},
      {"item robot id out of range", [](GossipMessage& m) { m.items[0].robot_id = 4000; },
       Reject::kItemBadRobotId},
      {"item from the future", [](GossipMessage& m) { m.items[0].timestamp = m.sent_tick + 500; },
       Reject::kItemFromFuture},
      {"population too large",
       [](GossipMessage& m) {
         edit(m, [](Genomes& p) {
           for (int i = 0; i < 20; ++i) p.push_back(testing::valid_genome(i, 1));
         });
       },
       Reject::kPopulationTooLarge},
      {"too few genes", [](GossipMessage& m) { edit(m, [](Genomes& p) { p[1].genes.pop_back(); }); }, Reject::kWrongGeneCount},
      {"no genes", [](GossipMessage& m) { edit(m, [](Genomes& p) { p[1].genes.clear(); }); }, Reject::kWrongGeneCount},
      {"too many genes", [](GossipMessage& m) { edit(m, [](Genomes& p) { p[1].genes.resize(1000000, 0.5); }); },
       Reject::kWrongGeneCount},
      {"NaN gene", [](GossipMessage& m) { edit(m, [](Genomes& p) { p[1].genes[3] = std::nan(""); }); }, Reject::kNonFinite},
      {"infinite sigma",
       [](GossipMessage& m) { edit(m, [](Genomes& p) { p[1].genes[kSigmaFirst] = std::numeric_limits<double>::infinity(); }); },
       Reject::kNonFinite},
      {"NaN fitness", [](GossipMessage& m) { edit(m, [](Genomes& p) { p[1].fitness = std::nan(""); }); }, Reject::kNonFinite},
      {"infinite fitness",
       [](GossipMessage& m) { edit(m, [](Genomes& p) { p[1].fitness = -std::numeric_limits<double>::infinity(); }); },
       Reject::kNonFinite},
      {"huge gene", [](GossipMessage& m) { edit(m, [](Genomes& p) { p[1].genes[0] = 1e300; }); }, Reject::kOutOfRange},
      {"negative sigma", [](GossipMessage& m) { edit(m, [](Genomes& p) { p[1].genes[kSigmaFirst + 2] = -0.1; }); },
       Reject::kOutOfRange},
      // The default gene space (bounded): |weight| <= 10, sigma in [0.001, 1].
      {"weight beyond weight_max", [](GossipMessage& m) { edit(m, [](Genomes& p) { p[1].genes[5] = -10.5; }); },
       Reject::kOutOfRange},
      {"sigma above sigma_max", [](GossipMessage& m) { edit(m, [](Genomes& p) { p[1].genes[kSigmaFirst + 1] = 1.5; }); },
       Reject::kOutOfRange},
      {"sigma below the floor", [](GossipMessage& m) { edit(m, [](Genomes& p) { p[1].genes[kSigmaFirst + 1] = 0.0009; }); },
       Reject::kOutOfRange},
      {"x_tau above 1", [](GossipMessage& m) { edit(m, [](Genomes& p) { p[1].genes[kTauGene] = 1.5; }); }, Reject::kOutOfRange},
      {"negative fitness", [](GossipMessage& m) { edit(m, [](Genomes& p) { p[1].fitness = -1; }); }, Reject::kOutOfRange},
      {"absurd fitness", [](GossipMessage& m) { edit(m, [](Genomes& p) { p[1].fitness = 1e12; }); }, Reject::kOutOfRange},
  };
}

TEST(NewscastValidationTest, MalformedMessagesAreRejectedWholeWithTheirReason) {
  for (const Case& c : message_cases()) {
    Newscast n = make_receiver();
    const auto cache_before = n.cache();
    GossipMessage m = valid_request();
    c.corrupt(m);
    std::vector<GossipMessage> out;
    n.on_message(std::move(m), kNow, testing::valid_population(kMe), out);
    EXPECT_EQ(n.stats().count(c.reason), 1u) << c.name;
    EXPECT_EQ(n.stats().messages_rejected(), 1u) << c.name;
    EXPECT_EQ(n.cache(), cache_before) << c.name;
    EXPECT_TRUE(out.empty()) << c.name << ": a rejected request is not answered";
  }
}

TEST(NewscastValidationTest, MalformedItemsAreDroppedAndTheRestIsUsed) {
  for (const Case& c : item_cases()) {
    Newscast n = make_receiver();
    const auto cache_before = n.cache();
    GossipMessage m = valid_request();
    c.corrupt(m);
    std::vector<GossipMessage> out;
    n.on_message(std::move(m), kNow, testing::valid_population(kMe), out);
    EXPECT_EQ(n.stats().count(c.reason), 1u) << c.name;
    EXPECT_EQ(n.stats().items_dropped(), 1u) << c.name;
    EXPECT_EQ(n.stats().messages_rejected(), 0u) << c.name;
    EXPECT_EQ(out.size(), 1u) << c.name << ": the request is still answered";
    // Old items untouched, the sender's valid item merged, the bad one absent.
    std::set<uint32_t> ids;
    for (const auto& item : n.cache()) ids.insert(item.robot_id);
    EXPECT_EQ(ids, (std::set<uint32_t>{1, 2, 3, 7})) << c.name;
    for (const auto& old : cache_before) {
      for (const auto& item : n.cache()) {
        if (item.robot_id == old.robot_id) {
          EXPECT_EQ(item, old) << c.name;
        }
      }
    }
  }
}

TEST(NewscastValidationTest, AValidMessageIsAcceptedAsIs) {
  Newscast n = make_receiver();
  std::vector<GossipMessage> out;
  n.on_message(valid_request(), kNow, testing::valid_population(kMe), out);
  EXPECT_EQ(n.stats().messages_rejected() + n.stats().items_dropped(), 0u);
  EXPECT_EQ(n.cache_fill(), 5u);
}

TEST(NewscastValidationTest, RandomGarbageNeverBreaksTheCacheInvariants) {
  Newscast n = make_receiver();
  Rng rng(123, 0);
  const auto own = testing::valid_population(kMe);
  std::vector<GossipMessage> out;
  const auto all = [] {
    auto v = message_cases();
    auto w = item_cases();
    v.insert(v.end(), w.begin(), w.end());
    return v;
  }();
  for (int k = 0; k < 3000; ++k) {
    GossipMessage m = valid_request(6 + rng.below(50));
    m.sent_tick = kNow + k;
    for (auto& item : m.items) item.timestamp = kNow + k - rng.below(50);
    const int corruptions = rng.below(3);
    for (int j = 0; j < corruptions; ++j) all[rng.below(all.size())].corrupt(m);
    n.on_message(std::move(m), kNow + k, own, out);
    out.clear();
    ASSERT_LE(n.cache_fill(), 20u);
    std::set<uint32_t> ids;
    for (const auto& item : n.cache()) {
      ASSERT_NE(item.robot_id, kMe);
      ASSERT_LE(item.robot_id, 99u);
      ASSERT_TRUE(ids.insert(item.robot_id).second);
      for (const auto& g : item.population) {
        ASSERT_EQ(g.genes.size(), static_cast<size_t>(kGeneCount));
        for (double v : g.genes) ASSERT_TRUE(std::isfinite(v));
        ASSERT_TRUE(std::isfinite(g.fitness));
      }
    }
  }
  EXPECT_GT(n.stats().messages_rejected(), 100u);
  EXPECT_GT(n.stats().items_dropped(), 100u);
}

// A robot flooded with garbage behaves exactly like one that hears nothing:
// rejected messages draw no random numbers and touch no state.
TEST(NewscastValidationTest, HostileTrafficDoesNotChangeARobotsBehaviour) {
  RobotDef def;
  def.newscast.max_robot_id = 99;
  InMemoryRadio quiet, noisy;
  Robot a(kMe, def, 42, &quiet, {7});
  Robot b(kMe, def, 42, &noisy, {7});
  testing::ToyTask task_a(1), task_b(1);
  std::optional<EvaluationReport> ra, rb;
  int pa = 0, pb = 0;
  const auto cases = message_cases();
  for (uint64_t t = 0; t < 20000; ++t) {
    GossipMessage m = valid_request();
    m.sent_tick = t;
    for (auto& item : m.items) item.timestamp = t;
    cases[t % cases.size()].corrupt(m);
    m.destination = m.destination == 6 ? 6 : kMe;  // delivered to b, whatever it says
    if (m.destination == kMe) noisy.send(m, t);
    const Motor ma = a.step(t, task_a.sense(), pa, ra);
    const Motor mb = b.step(t, task_b.sense(), pb, rb);
    ASSERT_EQ(ma, mb) << "tick " << t;
    if (rb) {  // the newscast health fields differ by design: b counts what it rejected
      rb->gossip_received = ra->gossip_received;
      rb->gossip_rejected = ra->gossip_rejected;
    }
    if (!(ra == rb)) {
      std::string st;
      for (int r = 0; r < kRejectCount; ++r) st += std::to_string(b.newscast_stats().rejected[r]) + " ";
      FAIL() << "tick " << t << " rejected " << st << " accepted " << b.newscast_stats().accepted;
    }
    pa = task_a.eat(ma);
    pb = task_b.eat(mb);
  }
  EXPECT_EQ(a.population(), b.population());
  EXPECT_GT(b.newscast_stats().messages_rejected(), 15000u);
  EXPECT_EQ(b.cache_fill(), 0u);
}

}  // namespace
}  // namespace swarm::robot
