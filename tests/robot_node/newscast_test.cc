// Newscast overlay behaviour (docs/design.md, "Newscast and how gossip is addressed") with N = 50 standalone Newscast
// state machines over InMemoryRadio, optionally behind a FaultyRadio.

#include "robot_node/newscast.h"

#include <cstdio>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "core/radio_faults.h"
#include "core/radio_memory.h"
#include "test_util.h"

namespace swarm::robot {
namespace {

constexpr uint32_t kN = 50;

class Overlay {
 public:
  explicit Overlay(FaultDef faults = FaultDef{}, uint64_t seed = 1, NewscastDef def = NewscastDef{})
      : faulty_(memory_, faults, seed), alive_(kN, true) {
    def.max_robot_id = kN - 1;
    for (uint32_t i = 0; i < kN; ++i) {
      // Bootstrapping: everyone knows robot 0; robot 0 knows robot 1.
      nodes_.push_back(std::make_unique<Newscast>(i, def, GeneSpace{}, seed * 1000 + i,
                                                  std::vector<uint32_t>{i == 0 ? 1u : 0u}));
      pops_.push_back(testing::valid_population(i));
    }
  }

  void step() {
    for (uint32_t i = 0; i < kN; ++i) {
      if (!alive_[i]) continue;
      inbox_.clear();
      faulty_.receive(i, now_, inbox_);
      for (auto& m : inbox_) nodes_[i]->on_message(std::move(m), now_, pops_[i], outbox_);
      nodes_[i]->tick(now_, pops_[i], outbox_);
      for (const auto& m : outbox_) faulty_.send(m, now_);
      outbox_.clear();
    }
    ++now_;
  }
  void run_periods(int periods) {
    for (int k = 0; k < periods * 100; ++k) step();
  }

  void kill(uint32_t i) {
    alive_[i] = false;
    faulty_.set_down(i, true);
  }

  std::string degrees() const {
    std::vector<int> in(kN, 0);
    std::string s;
    for (uint32_t i = 0; i < kN; ++i) {
      for (const auto& item : nodes_[i]->cache()) ++in[item.robot_id];
    }
    for (uint32_t i = 0; i < kN; ++i) {
      s += std::to_string(i) + ":" + std::to_string(nodes_[i]->cache_fill()) + "/" + std::to_string(in[i]) + " ";
    }
    return s;
  }
  std::vector<std::vector<uint32_t>> edges() const {
    std::vector<std::vector<uint32_t>> e(kN);
    for (uint32_t i = 0; i < kN; ++i) {
      for (const auto& item : nodes_[i]->cache()) e[i].push_back(item.robot_id);
    }
    return e;
  }
  // Strongly: every live robot reaches every other along cache links.
  bool connected() const { return testing::strongly_connected(edges(), alive_); }
  // Weakly: the same with links taken in both directions.
  bool weakly_connected() const {
    auto e = edges();
    auto both = e;
    for (uint32_t i = 0; i < kN; ++i) {
      for (uint32_t v : e[i]) both[v].push_back(i);
    }
    return testing::strongly_connected(both, alive_);
  }
  // Live robots whose item is in no live robot's cache (in-degree 0).
  std::vector<uint32_t> invisible() const {
    std::vector<int> in(kN, 0);
    for (uint32_t i = 0; i < kN; ++i) {
      if (!alive_[i]) continue;
      for (const auto& item : nodes_[i]->cache()) ++in[item.robot_id];
    }
    std::vector<uint32_t> out;
    for (uint32_t i = 0; i < kN; ++i) {
      if (alive_[i] && in[i] == 0) out.push_back(i);
    }
    return out;
  }
  size_t min_fill() const {
    size_t m = 1000;
    for (uint32_t i = 0; i < kN; ++i) {
      if (alive_[i]) m = std::min(m, nodes_[i]->cache_fill());
    }
    return m;
  }
  // Items about dead robots still held by live ones.
  int dead_items() const {
    int n = 0;
    for (uint32_t i = 0; i < kN; ++i) {
      if (!alive_[i]) continue;
      for (const auto& item : nodes_[i]->cache()) n += !alive_[item.robot_id];
    }
    return n;
  }

  Newscast& node(uint32_t i) { return *nodes_[i]; }
  std::vector<GenomeRecord>& population(uint32_t i) { return pops_[i]; }
  uint64_t now() const { return now_; }
  const FaultyRadio& radio() const { return faulty_; }

 private:
  InMemoryRadio memory_;
  FaultyRadio faulty_;
  std::vector<std::unique_ptr<Newscast>> nodes_;
  std::vector<std::vector<GenomeRecord>> pops_;
  std::vector<bool> alive_;
  std::vector<GossipMessage> inbox_, outbox_;
  uint64_t now_ = 0;
};

void check_cache_invariants(const Newscast& n) {
  ASSERT_LE(n.cache_fill(), n.def().cache_size);
  std::set<uint32_t> ids;
  for (const auto& item : n.cache()) {
    EXPECT_NE(item.robot_id, n.self());
    EXPECT_TRUE(ids.insert(item.robot_id).second);
  }
  EXPECT_TRUE(std::is_sorted(n.cache().begin(), n.cache().end(),
                             [](const CacheItem& a, const CacheItem& b) {
                               return a.timestamp > b.timestamp;
                             }));
}

TEST(NewscastTest, CachesFillAndTheOverlayStaysStronglyConnectedWithoutLoss) {
  Overlay o;
  int periods_to_fill = -1;
  for (int p = 1; p <= 60; ++p) {
    o.run_periods(1);
    if (periods_to_fill < 0 && o.min_fill() == 20) periods_to_fill = p;
    if (p >= 10) {
      ASSERT_TRUE(o.connected()) << "period " << p;
    }
  }
  // Measured: 5 periods from a star bootstrap (everyone knows only robot 0).
  EXPECT_GT(periods_to_fill, 0);
  EXPECT_LE(periods_to_fill, 10);
  EXPECT_EQ(o.min_fill(), 20u);
  for (uint32_t i = 0; i < kN; ++i) {
    check_cache_invariants(o.node(i));
    EXPECT_EQ(o.node(i).stats().messages_rejected(), 0u);
    EXPECT_EQ(o.node(i).stats().exchanges_timed_out, 0u);
  }
}

class NewscastLossTest : public ::testing::TestWithParam<double> {};

// Under loss the overlay stays weakly connected at every check. Strong
// connectivity can lapse for a moment: a robot whose last requests were all
// lost has its item age out of every cache (in-degree 0) until its next
// request gets through, while it still knows 20 peers. Measured over seeds
// 1-10, 85 checks each: strongly connected in 98.8% (20%) and 96.7% (50%) of
// checks, never invisible for more than 3 (20%) or 4 (50%) periods in a row
// (measured before seed peers were also used while the cache is not full;
// the bounds asserted below still hold since).
void expect_connected_under(const FaultDef& f, uint64_t seed, int periods) {
  Overlay o(f, seed);
  o.run_periods(15);
  int strong = 0, longest_invisible = 0;
  std::vector<int> run(kN, 0);
  for (int p = 0; p < periods; ++p) {
    o.run_periods(1);
    ASSERT_TRUE(o.weakly_connected()) << "period " << p;
    strong += o.connected();
    std::vector<bool> now_invisible(kN, false);
    for (uint32_t i : o.invisible()) now_invisible[i] = true;
    for (uint32_t i = 0; i < kN; ++i) {
      run[i] = now_invisible[i] ? run[i] + 1 : 0;
      longest_invisible = std::max(longest_invisible, run[i]);
    }
  }
  EXPECT_GE(strong, 0.9 * periods);
  EXPECT_LE(longest_invisible, 8);
  EXPECT_EQ(o.min_fill(), 20u);
  for (uint32_t i = 0; i < kN; ++i) {
    check_cache_invariants(o.node(i));
    // Never stalls: one exchange per period, lost or not.
    EXPECT_GE(o.node(i).stats().exchanges_started, static_cast<uint64_t>(15 + periods - 1));
  }
}

TEST_P(NewscastLossTest, CacheStaysConnectedUnderIndependentLoss) {
  FaultDef f;
  f.loss = GetParam();
  expect_connected_under(f, 3, 60);
  // A lost request or reply shows up as a timeout: P = 1 - (1-p)^2.
  Overlay o(f, 4);
  o.run_periods(40);
  uint64_t timed_out = 0, started = 0;
  for (uint32_t i = 0; i < kN; ++i) {
    timed_out += o.node(i).stats().exchanges_timed_out;
    started += o.node(i).stats().exchanges_started;
  }
  const double expect = 1.0 - (1.0 - f.loss) * (1.0 - f.loss);
  EXPECT_NEAR(timed_out / static_cast<double>(started), expect, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Loss, NewscastLossTest, ::testing::Values(0.2, 0.5),
                         [](const auto& info) { return info.param < 0.3 ? "Loss20" : "Loss50"; });

// Bursts are each robot's own (FaultyRadio: one channel per sender): a robot
// whose messages are lost for ~10 in a row sends no fresh item of itself for
// 5-10 periods, and newscast's caches, which keep the 20 freshest items of 50
// robots, forget it within a few periods. So the whole overlay is rarely
// strongly connected; what holds is that few robots are invisible at once and
// each comes back when its burst ends. Measured over seeds 1-10, 40 checks
// each: strongly connected in 0-25% of checks, 1.0-2.8 robots invisible per
// check (of 50), longest invisibility 8-17 periods; weakly disconnected in
// 6-17 checks of 3 seeds (a robot silent for a long burst whose own cache
// emptied by age).
TEST(NewscastTest, UnderBurstyLossFewRobotsAreInvisibleAndNoneForLong) {
  FaultDef f;
  f.gilbert_elliott = true;
  f.p_good_to_bad = 0.05;
  f.p_bad_to_good = 0.1;  // bursts of ~10 messages; a third of the time bad
  f.loss_in_bad = 0.9;
  f.duplicate = 0.05;
  Overlay o(f, 4);
  o.run_periods(15);
  constexpr int kPeriods = 40;
  size_t invisible = 0;
  int longest_invisible = 0;
  std::vector<int> run(kN, 0);
  for (int p = 0; p < kPeriods; ++p) {
    o.run_periods(1);
    std::vector<bool> now_invisible(kN, false);
    for (uint32_t i : o.invisible()) now_invisible[i] = true;
    for (uint32_t i = 0; i < kN; ++i) {
      invisible += now_invisible[i];
      run[i] = now_invisible[i] ? run[i] + 1 : 0;
      longest_invisible = std::max(longest_invisible, run[i]);
    }
  }
  EXPECT_LE(invisible, 3u * kPeriods);  // seed 4: 1.73 a check
  EXPECT_LE(longest_invisible, 20);     // seed 4: 13
  for (uint32_t i = 0; i < kN; ++i) {
    check_cache_invariants(o.node(i));
    // Never stalls: one exchange per period, lost or not.
    EXPECT_GE(o.node(i).stats().exchanges_started, static_cast<uint64_t>(15 + kPeriods - 1));
  }
}

TEST(NewscastTest, DeadRobotsAgeOutAndTheRestStayConnected) {
  // Half the swarm dies at once. While the dead items are still in the caches
  // the live overlay can lose strong connectivity for a moment (a live robot
  // whose item was pushed out everywhere); it must stay weakly connected at
  // every check and strongly connected at most of them. Measured over seeds
  // 1-10: strongly connected in 380 of 400 checks (95%).
  int strong = 0, checks = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    Overlay o(FaultDef{}, seed);
    o.run_periods(20);
    ASSERT_TRUE(o.connected()) << "seed " << seed;
    for (uint32_t i = kN / 2; i < kN; ++i) o.kill(i);
    int periods_to_forget = -1;
    for (int p = 1; p <= 40; ++p) {
      o.run_periods(1);
      ASSERT_TRUE(o.weakly_connected()) << "seed " << seed << " period " << p;
      strong += o.connected();
      ++checks;
      if (periods_to_forget < 0 && o.dead_items() == 0) periods_to_forget = p;
    }
    // 24 live peers keep refreshing their items, so the frozen items of the
    // dead fall to the bottom and out of the 20 freshest. Measured: 5-8
    // periods; the age limit (30 periods) is the backstop.
    EXPECT_GT(periods_to_forget, 0) << "seed " << seed;
    EXPECT_LE(periods_to_forget, 30) << "seed " << seed;
    EXPECT_EQ(o.min_fill(), 20u) << "seed " << seed;
    EXPECT_TRUE(o.connected()) << "seed " << seed << ": not strongly connected at the end";
  }
  std::printf("strongly connected in %d of %d checks\n", strong, checks);
  EXPECT_GE(strong, checks * 9 / 10);
}

// A partition longer than max_item_age leaves two overlays of full caches
// that never contact each other again (newscast as specified); with
// seed_contact a robot with a full cache sometimes contacts a seed peer,
// and the halves find each other once the partition heals.
TEST(NewscastTest, ALongPartitionHealsOnlyWithSeedContacts) {
  FaultDef f;
  f.partitions.push_back({2, 2000, 12000});  // 100 periods, max_item_age 30
  for (double seed_contact : {0.0, 0.05}) {
    NewscastDef def;
    def.seed_contact = seed_contact;
    Overlay o(f, 3, def);
    o.run_periods(120);  // the partition, then 0 periods after it
    EXPECT_FALSE(o.weakly_connected()) << "seed_contact " << seed_contact << ": " << o.degrees();
    EXPECT_EQ(o.min_fill(), 20u);
    o.run_periods(50);
    if (seed_contact == 0.0) {
      EXPECT_FALSE(o.weakly_connected()) << "healed without seed contacts: " << o.degrees();
    } else {
      EXPECT_TRUE(o.connected()) << "not one overlay 50 periods after the heal: " << o.degrees();
    }
  }
}

TEST(NewscastTest, ItemsAgeOutEvenWhenTheLiveSwarmCannotFillTheCache) {
  Overlay o(FaultDef{}, 6);
  o.run_periods(20);
  for (uint32_t i = 10; i < kN; ++i) o.kill(i);  // 10 live: caches cannot stay full of live items
  o.run_periods(40);                             // > max_item_age = 30 periods
  EXPECT_EQ(o.dead_items(), 0);
  EXPECT_EQ(o.min_fill(), 9u);
  EXPECT_TRUE(o.connected());
}

TEST(NewscastTest, AGenomeInjectedAtOneRobotReachesMostRobotsInLogNPeriods) {
  Overlay o(FaultDef{}, 7);
  o.run_periods(20);
  // Robot 0 gets a new genome; a robot "has seen it" once an item about robot
  // 0 carrying it has been in its cache.
  const uint64_t marker = 0xABCDEF;
  o.population(0)[0].id = marker;
  std::vector<bool> seen(kN, false);
  seen[0] = true;
  int periods_to_90 = -1;
  for (int tick = 1; tick <= 30 * 100; ++tick) {
    o.step();
    for (uint32_t i = 1; i < kN; ++i) {
      for (const auto& item : o.node(i).cache()) {
        if (item.robot_id == 0 && item.population[0].id == marker) seen[i] = true;
      }
    }
    if (std::count(seen.begin(), seen.end(), true) >= 0.9 * kN) {
      periods_to_90 = (tick + 99) / 100;
      break;
    }
  }
  // Epidemic spread: each period every informed robot passes on what it
  // holds to a random peer and learns from another, so the informed set grows
  // geometrically: ~log2(N) = 5.6 periods plus the time it takes the fresh
  // item to be picked (it competes with 19 others). Measured: 6 periods (seed
  // 7); other seeds 5-8. Bound: 3 log2(N) = 17, generous for other seeds.
  EXPECT_GT(periods_to_90, 0);
  EXPECT_LE(periods_to_90, static_cast<int>(3 * std::log2(static_cast<double>(kN))));
}

TEST(NewscastTest, FirstExchangesAreStaggeredWithinThePeriod) {
  Overlay o;
  std::set<uint64_t> send_ticks;
  std::vector<uint64_t> started(kN, 0);
  for (int t = 0; t < 100; ++t) {
    o.step();
    for (uint32_t i = 0; i < kN; ++i) {
      if (o.node(i).stats().exchanges_started > started[i]) {
        started[i] = o.node(i).stats().exchanges_started;
        send_ticks.insert(o.now() - 1);
      }
    }
  }
  for (uint32_t i = 0; i < kN; ++i) EXPECT_EQ(started[i], 1u);
  // 50 draws from 100 ticks: ~40 distinct expected.
  EXPECT_GT(send_ticks.size(), 30u);
}

TEST(NewscastTest, ExchangeWithADeadPeerTimesOutAndNeverStalls) {
  NewscastDef def;
  Newscast n(1, def, GeneSpace{}, 3, {2});  // robot 2 never answers
  std::vector<GossipMessage> out;
  const auto pop = testing::valid_population(1);
  for (uint64_t t = 0; t < 1000; ++t) n.tick(t, pop, out);
  EXPECT_EQ(out.size(), 10u);  // one request per period
  for (const auto& m : out) {
    EXPECT_EQ(m.kind, GossipKind::kRequest);
    EXPECT_EQ(m.destination, 2u);
    ASSERT_EQ(m.items.size(), 1u);  // empty cache: only the fresh item about itself
    EXPECT_EQ(m.items[0].robot_id, 1u);
    EXPECT_EQ(m.items[0].timestamp, m.sent_tick);
  }
  EXPECT_GE(n.stats().exchanges_timed_out, 9u);
}

TEST(NewscastTest, RequestIsAnsweredWithTheCacheBeforeMerging) {
  NewscastDef def;
  Newscast a(1, def, GeneSpace{}, 3, {2});
  Newscast b(2, def, GeneSpace{}, 4, {});
  const auto pa = testing::valid_population(1);
  const auto pb = testing::valid_population(2);
  std::vector<GossipMessage> to_b, to_a;
  uint64_t t = 0;
  for (; to_b.empty(); ++t) a.tick(t, pa, to_b);
  ASSERT_EQ(to_b.size(), 1u);
  b.on_message(std::move(to_b[0]), t, pb, to_a);
  ASSERT_EQ(to_a.size(), 1u);
  const GossipMessage& reply = to_a[0];
  EXPECT_EQ(reply.kind, GossipKind::kReply);
  EXPECT_EQ(reply.destination, 1u);
  ASSERT_EQ(reply.items.size(), 1u);  // b's cache was empty: only b's own item
  EXPECT_EQ(reply.items[0].robot_id, 2u);
  EXPECT_EQ(reply.items[0].population, pb);
  ASSERT_EQ(b.cache_fill(), 1u);  // b learnt about a
  EXPECT_EQ(b.cache()[0].population, pa);
  std::vector<GossipMessage> none;
  a.on_message(std::move(to_a[0]), t + 1, pa, none);
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(a.stats().exchanges_completed, 1u);
  ASSERT_EQ(a.cache_fill(), 1u);
  EXPECT_EQ(a.cache()[0].robot_id, 2u);
}

TEST(NewscastTest, MergeKeepsTheFreshestItemPerRobot) {
  NewscastDef def;
  def.cache_size = 3;
  def.max_message_items = 10;
  Newscast n(0, def, GeneSpace{}, 1, {});
  const auto own = testing::valid_population(0);
  std::vector<GossipMessage> out;
  auto request = [&](uint32_t from, std::vector<CacheItem> items, uint64_t now) {
    GossipMessage m;
    m.kind = GossipKind::kRequest;
    m.sender = from;
    m.destination = 0;
    m.sent_tick = now;
    m.items = std::move(items);
    n.on_message(std::move(m), now, own, out);
  };
  using testing::valid_item;
  request(5, {valid_item(1, 10), valid_item(2, 20), valid_item(5, 30)}, 30);
  request(6, {valid_item(1, 40), valid_item(2, 5), valid_item(6, 35)}, 40);
  std::vector<std::pair<uint32_t, uint64_t>> got;
  for (const auto& item : n.cache()) got.emplace_back(item.robot_id, item.timestamp);
  // Freshest three, one per robot: 1@40, 6@35, 5@30 (2@20 falls out).
  EXPECT_EQ(got, (std::vector<std::pair<uint32_t, uint64_t>>{{1, 40}, {6, 35}, {5, 30}}));
}

}  // namespace
}  // namespace swarm::robot
