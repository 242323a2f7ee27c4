#include "core/radio_faults.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/radio_memory.h"

namespace swarm {
namespace {

GossipMessage msg(uint32_t from, uint32_t to, uint64_t exchange_id = 0) {
  GossipMessage m;
  m.sender = from;
  m.destination = to;
  m.exchange_id = exchange_id;
  return m;
}

// Sends `n` messages 0 -> 1, one per tick, and returns which were lost (in
// send order), judged by the exchange ids that come out.
std::vector<bool> lost_pattern(FaultyRadio& radio, int n) {
  std::vector<bool> lost(n, true);
  std::vector<GossipMessage> got;
  for (int t = 0; t < n; ++t) {
    radio.send(msg(0, 1, t), t);
    radio.receive(1, t + 1, got);
  }
  radio.receive(1, n + 1, got);
  for (const auto& m : got) lost[m.exchange_id] = false;
  return lost;
}

TEST(FaultyRadioTest, IndependentLossRateIsCloseToP) {
  InMemoryRadio inner;
  FaultDef def;
  def.loss = 0.3;
  FaultyRadio radio(inner, def, 42);
  const int n = 20000;
  const auto lost = lost_pattern(radio, n);
  int count = 0;
  for (bool l : lost) count += l;
  // Binomial sd = sqrt(n p (1-p)) ~ 65 messages; allow ~4.5 sd.
  EXPECT_NEAR(count / static_cast<double>(n), 0.3, 0.015);
  EXPECT_EQ(radio.counters().sent, static_cast<uint64_t>(n));
  EXPECT_EQ(radio.counters().dropped_loss, static_cast<uint64_t>(count));
  EXPECT_EQ(radio.counters().delivered, static_cast<uint64_t>(n - count));
}

TEST(FaultyRadioTest, GilbertElliottLossComesInBurstsOfMeanLengthOneOverPBadToGood) {
  InMemoryRadio inner;
  FaultDef def;
  def.gilbert_elliott = true;
  def.p_good_to_bad = 0.02;
  def.p_bad_to_good = 0.25;
  def.loss_in_good = 0.0;
  def.loss_in_bad = 1.0;
  FaultyRadio radio(inner, def, 7);
  const int n = 200000;
  const auto lost = lost_pattern(radio, n);
  int bursts = 0, lost_total = 0;
  for (int i = 0; i < n; ++i) {
    lost_total += lost[i];
    if (lost[i] && (i == 0 || !lost[i - 1])) ++bursts;
  }
  const double mean_burst = lost_total / static_cast<double>(bursts);
  EXPECT_NEAR(mean_burst, 1.0 / def.p_bad_to_good, 0.3);  // 4 +- 7.5%
  // Stationary share of the bad state: p_gb / (p_gb + p_bg) = 0.074.
  EXPECT_NEAR(lost_total / static_cast<double>(n), 0.02 / 0.27, 0.01);
  // Independent loss at the same rate would give bursts of ~1.08.
  EXPECT_GT(mean_burst, 3.0);
}

// Each sender has its own channel: ten robots sending in turn, as a swarm
// does within a tick, each still sees bursts of mean length 1/p_bad_to_good
// in its own messages. (One channel for the swarm gave each sender runs of
// ~1.3: its neighbours' messages stepped the chain between two of its own.)
TEST(FaultyRadioTest, BurstsAreEachSendersOwn) {
  InMemoryRadio inner;
  FaultDef def;
  def.gilbert_elliott = true;
  def.p_good_to_bad = 0.1;
  def.p_bad_to_good = 0.1;  // the grid's burst50: bursts of 10, half the time bad
  FaultyRadio radio(inner, def, 3);
  constexpr uint32_t kSenders = 10;
  constexpr int kRounds = 20000;
  std::vector<GossipMessage> got;
  for (int t = 0; t < kRounds; ++t) {
    for (uint32_t s = 0; s < kSenders; ++s) radio.send(msg(s, kSenders, t), t);
    radio.receive(kSenders, t + 1, got);
  }
  radio.receive(kSenders, kRounds + 1, got);
  std::vector<std::vector<bool>> lost(kSenders, std::vector<bool>(kRounds, true));
  for (const auto& m : got) lost[m.sender][m.exchange_id] = false;
  for (uint32_t s = 0; s < kSenders; ++s) {
    int bursts = 0, lost_total = 0;
    for (int i = 0; i < kRounds; ++i) {
      lost_total += lost[s][i];
      if (lost[s][i] && (i == 0 || !lost[s][i - 1])) ++bursts;
    }
    EXPECT_NEAR(lost_total / static_cast<double>(kRounds), 0.5, 0.05) << "sender " << s;
    EXPECT_NEAR(lost_total / static_cast<double>(bursts), 10.0, 1.5) << "sender " << s;
  }
  // The state checkpoints by sender.
  const FaultyRadio::State st = radio.state();
  for (uint32_t s = 0; s < kSenders; ++s) EXPECT_EQ(st.bad.count(s) != 0, radio.channel_bad(s));
}

TEST(FaultyRadioTest, DownNodeSendsAndReceivesNothingUntilBackUp) {
  InMemoryRadio inner;
  FaultyRadio radio(inner, FaultDef{}, 1);
  radio.send(msg(1, 2), 0);  // in flight before 2 goes down
  radio.set_down(2, true);
  EXPECT_TRUE(radio.is_down(2));
  radio.send(msg(1, 2), 1);
  radio.send(msg(2, 1), 1);
  std::vector<GossipMessage> got;
  radio.receive(2, 5, got);
  radio.receive(1, 5, got);
  EXPECT_TRUE(got.empty());
  EXPECT_EQ(radio.counters().dropped_down, 3u);  // two at send, one drained at receive
  radio.set_down(2, false);
  radio.send(msg(1, 2, 9), 6);
  radio.receive(2, 7, got);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].exchange_id, 9u);
}

TEST(FaultyRadioTest, DelayHoldsMessagesForTheGivenTicks) {
  InMemoryRadio inner;
  FaultDef def;
  def.delay = 5;
  FaultyRadio radio(inner, def, 1);
  radio.send(msg(0, 1, 1), 10);
  radio.send(msg(0, 1, 2), 12);
  std::vector<GossipMessage> got;
  std::vector<uint64_t> arrival;
  for (uint64_t t = 10; t < 30; ++t) {
    got.clear();
    radio.receive(1, t, got);
    for (auto& m : got) arrival.push_back(t * 100 + m.exchange_id);
  }
  // Without delay they would arrive at 11 and 13.
  EXPECT_EQ(arrival, (std::vector<uint64_t>{1601, 1802}));
}

TEST(FaultyRadioTest, DuplicationDeliversSomeMessagesTwice) {
  InMemoryRadio inner;
  FaultDef def;
  def.duplicate = 0.25;
  FaultyRadio radio(inner, def, 3);
  std::vector<GossipMessage> got;
  const int n = 8000;
  for (int t = 0; t < n; ++t) radio.send(msg(0, 1, t), t);
  radio.receive(1, n + 1, got);
  EXPECT_NEAR((got.size() - n) / static_cast<double>(n), 0.25, 0.02);
  EXPECT_EQ(radio.counters().duplicated, got.size() - n);
  EXPECT_EQ(radio.counters().forwarded, got.size());
}

// The wrapper must not assume anything about the inner radio: here an inner
// radio that delivers at once and in reverse order.
class ReversingRadio : public Radio {
 public:
  void send(GossipMessage m, uint64_t) override { q_.push_back(std::move(m)); }
  void receive(uint32_t node, uint64_t, std::vector<GossipMessage>& out) override {
    for (auto it = q_.rbegin(); it != q_.rend(); ++it) {
      if (it->destination == node) out.push_back(*it);
    }
    std::erase_if(q_, [&](const GossipMessage& m) { return m.destination == node; });
  }

 private:
  std::vector<GossipMessage> q_;
};

TEST(FaultyRadioTest, WrapsAnyRadioAndKeepsItsOrder) {
  ReversingRadio inner;
  FaultyRadio radio(inner, FaultDef{}, 1);
  radio.send(msg(0, 1, 1), 0);
  radio.send(msg(0, 1, 2), 0);
  std::vector<GossipMessage> got;
  radio.receive(1, 0, got);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].exchange_id, 2u);
  EXPECT_EQ(got[1].exchange_id, 1u);
}

TEST(FaultyRadioTest, SameSeedSameFaults) {
  FaultDef def;
  def.loss = 0.2;
  def.duplicate = 0.1;
  def.gilbert_elliott = true;
  def.p_good_to_bad = 0.05;
  def.p_bad_to_good = 0.3;
  InMemoryRadio i1, i2;
  FaultyRadio a(i1, def, 99), b(i2, def, 99);
  EXPECT_EQ(lost_pattern(a, 3000), lost_pattern(b, 3000));
}

TEST(FaultyRadioTest, APartitionDropsOnlyBetweenGroupsAndOnlyWhileOn) {
  InMemoryRadio inner;
  FaultDef def;
  def.partitions.push_back({2, 100, 200});  // even ids | odd ids, ticks [100, 200)
  FaultyRadio radio(inner, def, 1);
  std::vector<GossipMessage> got;
  auto through = [&](uint32_t from, uint32_t to, uint64_t t) {
    got.clear();
    radio.send(msg(from, to), t);
    radio.receive(to, t + 1, got);  // the in-memory radio delivers next tick
    return got.size() == 1;
  };
  EXPECT_TRUE(through(0, 1, 99));    // not yet
  EXPECT_FALSE(through(0, 1, 100));  // across
  EXPECT_FALSE(through(3, 2, 150));
  EXPECT_TRUE(through(0, 2, 150));   // within a group
  EXPECT_TRUE(through(1, 3, 199));
  EXPECT_TRUE(through(0, 1, 200));   // healed
  EXPECT_EQ(radio.counters().dropped_partition, 2u);
  EXPECT_TRUE(radio.partitioned(4, 7, 120));
  EXPECT_FALSE(radio.partitioned(4, 6, 120));
}

TEST(FaultyRadioTest, ThreeGroupsSplitByIdModuloThree) {
  InMemoryRadio inner;
  FaultDef def;
  def.partitions.push_back({3, 0, 10});
  FaultyRadio radio(inner, def, 1);
  EXPECT_FALSE(radio.partitioned(0, 3, 5));
  EXPECT_TRUE(radio.partitioned(0, 1, 5));
  EXPECT_TRUE(radio.partitioned(1, 2, 5));
  EXPECT_FALSE(radio.partitioned(2, 5, 5));
}

TEST(FaultyRadioTest, ReorderingLetsLaterMessagesOvertakeAndLosesNone) {
  InMemoryRadio inner;
  FaultDef def;
  def.reorder = 0.3;
  def.reorder_max_ticks = 5;
  FaultyRadio radio(inner, def, 9);
  std::vector<GossipMessage> got;
  const int n = 5000;
  for (int t = 0; t < n; ++t) {
    radio.send(msg(0, 1, t), t);
    radio.receive(1, t, got);
  }
  for (int t = n; t < n + 6; ++t) radio.receive(1, t, got);
  ASSERT_EQ(got.size(), static_cast<size_t>(n));  // every one, once
  int overtaken = 0;
  uint64_t highest = 0;
  for (const auto& m : got) {
    if (m.exchange_id < highest) ++overtaken;
    highest = std::max(highest, m.exchange_id);
  }
  EXPECT_GT(overtaken, n / 10);
  EXPECT_NEAR(radio.counters().reordered / static_cast<double>(n), 0.3, 0.03);
  EXPECT_EQ(radio.counters().delivered, static_cast<uint64_t>(n));
}

TEST(FaultyRadioTest, ReorderedMessagesAreHeldAtMostTheirMaximum) {
  InMemoryRadio inner;
  FaultDef def;
  def.delay = 2;
  def.reorder = 1.0;
  def.reorder_max_ticks = 3;
  FaultyRadio radio(inner, def, 5);
  std::vector<GossipMessage> got;
  radio.send(msg(0, 1, 7), 0);
  int at = -1;
  for (int t = 0; t < 10 && at < 0; ++t) {
    radio.receive(1, t, got);
    if (!got.empty()) at = t;
  }
  EXPECT_GE(at, 3);  // delay 2, then 1..3 more
  EXPECT_LE(at, 5);
}

}  // namespace
}  // namespace swarm
