// Checkpoints (docs/design.md, "Data at rest and on the wire"): a robot restored from its saved state continues
// bit-identically, in motors, reports and the gossip it sends.

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/radio_memory.h"
#include "robot_node/robot.h"
#include "robot_state.pb.h"
#include "test_util.h"

namespace swarm::robot {
namespace {

constexpr uint32_t kRobots = 6;

// Records every message sent through it.
class RecordingRadio : public Radio {
 public:
  explicit RecordingRadio(Radio& inner) : inner_(inner) {}
  void send(GossipMessage m, uint64_t now) override {
    log.push_back(m);
    inner_.send(std::move(m), now);
  }
  void receive(uint32_t node, uint64_t now, std::vector<GossipMessage>& out) override {
    inner_.receive(node, now, out);
  }
  std::vector<GossipMessage> log;

 private:
  Radio& inner_;
};

struct Trace {
  std::vector<Motor> motors;
  std::vector<EvaluationReport> reports;
};

// A small swarm on the toy task. Same seeds, same run.
class MiniSwarm {
 public:
  MiniSwarm() : radio_(memory_) {
    RobotDef def;
    def.newscast.max_robot_id = kRobots - 1;
    def.newscast.cache_size = 4;
    def.newscast.period = 20;
    def.newscast.reply_timeout = 10;
    def.evolution.tau_min = 20;
    def.evolution.tau_max = 400;
    def_ = def;
    for (uint32_t i = 0; i < kRobots; ++i) {
      robots_.push_back(std::make_unique<Robot>(i, def, 2024, &radio_, std::vector<uint32_t>{0, 1}));
      tasks_.emplace_back(100 + i);
    }
    plants_.assign(kRobots, 0);
  }

  void run(uint64_t ticks, Trace* trace) {
    std::optional<EvaluationReport> report;
    for (uint64_t k = 0; k < ticks; ++k, ++now_) {
      for (uint32_t i = 0; i < kRobots; ++i) {
        const Motor m = robots_[i]->step(now_, tasks_[i].sense(), plants_[i], report);
        plants_[i] = tasks_[i].eat(m);
        if (trace) {
          trace->motors.push_back(m);
          if (report) trace->reports.push_back(*report);
        }
      }
    }
  }

  // Replaces every robot by a new one (different seed) restored from the
  // serialized state of the old one.
  void restart_all_from_checkpoints() {
    for (uint32_t i = 0; i < kRobots; ++i) {
      proto::RobotState st;
      robots_[i]->save(&st);
      const std::string bytes = st.SerializeAsString();
      proto::RobotState parsed;
      ASSERT_TRUE(parsed.ParseFromString(bytes));
      auto fresh = std::make_unique<Robot>(i, def_, 999, &radio_, std::vector<uint32_t>{});
      ASSERT_EQ(fresh->restore(parsed), "");
      robots_[i] = std::move(fresh);
    }
  }

  Robot& robot(uint32_t i) { return *robots_[i]; }
  const std::vector<GossipMessage>& sent() const { return radio_.log; }

 private:
  RobotDef def_;
  InMemoryRadio memory_;
  RecordingRadio radio_;
  std::vector<std::unique_ptr<Robot>> robots_;
  std::vector<testing::ToyTask> tasks_;
  std::vector<int> plants_;
  uint64_t now_ = 0;
};

TEST(SnapshotTest, RestoredRobotsContinueBitIdentically) {
  MiniSwarm a, b;
  a.run(3333, nullptr);
  b.run(3333, nullptr);
  // The checkpoint lands mid-evaluation and, for some robots, mid-exchange.
  int pending = 0, mid_child = 0;
  for (uint32_t i = 0; i < kRobots; ++i) {
    pending += b.robot(i).newscast().exchange_pending();
    mid_child += b.robot(i).evaluating_child() && b.robot(i).evaluation_ticks() > 0;
    EXPECT_GT(b.robot(i).cache_fill(), 0u);
  }
  EXPECT_GT(pending + mid_child, 0);
  b.restart_all_from_checkpoints();
  const size_t sent_before = a.sent().size();
  ASSERT_EQ(sent_before, b.sent().size());
  Trace ta, tb;
  a.run(5000, &ta);
  b.run(5000, &tb);
  EXPECT_EQ(ta.motors, tb.motors);
  EXPECT_EQ(ta.reports, tb.reports);
  EXPECT_GT(ta.reports.size(), 50u);
  ASSERT_EQ(a.sent().size(), b.sent().size());
  EXPECT_GT(a.sent().size(), sent_before + 1000);
  for (size_t k = sent_before; k < a.sent().size(); ++k) {
    ASSERT_EQ(a.sent()[k], b.sent()[k]) << "message " << k;
  }
}

TEST(SnapshotTest, SaveRestoreSaveRoundTrips) {
  MiniSwarm s;
  for (int round = 0; round < 40; ++round) {  // checkpoints at many phases
    s.run(97, nullptr);
    for (uint32_t i = 0; i < kRobots; ++i) {
      proto::RobotState first;
      s.robot(i).save(&first);
      RobotDef def = s.robot(i).def();
      Robot copy(i, def, 1, nullptr, {});
      ASSERT_EQ(copy.restore(first), "");
      proto::RobotState second;
      copy.save(&second);
      ASSERT_TRUE(first.SerializeAsString() == second.SerializeAsString())
          << "round " << round << " robot " << i;
      EXPECT_EQ(copy.population(), s.robot(i).population());
      EXPECT_EQ(copy.cache(), s.robot(i).cache());
      EXPECT_EQ(copy.current_genome(), s.robot(i).current_genome());
      EXPECT_EQ(copy.tau(), s.robot(i).tau());
      EXPECT_EQ(copy.last_fitness(), s.robot(i).last_fitness());
      EXPECT_EQ(copy.newscast_stats().requests_sent, s.robot(i).newscast_stats().requests_sent);
    }
  }
}

TEST(SnapshotTest, BadCheckpointsAreRefusedAndLeaveTheRobotUnchanged) {
  MiniSwarm s;
  s.run(1500, nullptr);
  proto::RobotState good;
  s.robot(2).save(&good);
  struct Case {
    const char* name;
    void (*edit)(proto::RobotState&);
    const char* reason;
  };
  const Case cases[] = {
      {"other robot", [](proto::RobotState& st) { st.set_robot_id(3); }, "state is of robot 3"},
      {"version", [](proto::RobotState& st) { st.set_format_version(7); }, "format_version"},
      {"population size", [](proto::RobotState& st) { st.mutable_population()->RemoveLast(); },
       "population has 2 genomes"},
      {"short genome", [](proto::RobotState& st) { st.mutable_population(0)->mutable_genes()->RemoveLast(); },
       "genes"},
      {"NaN gene", [](proto::RobotState& st) { st.mutable_population(1)->set_genes(0, std::nan("")); },
       "non-finite"},
      {"rng", [](proto::RobotState& st) { st.clear_rng(); }, "rng"},
      {"ticks", [](proto::RobotState& st) { st.mutable_evaluation()->set_ticks(100000); }, "ticks"},
      {"cache item about self",
       [](proto::RobotState& st) { st.mutable_newscast()->mutable_cache(0)->set_robot_id(2); },
       "about this robot"},
      {"newscast rng", [](proto::RobotState& st) { st.mutable_newscast()->clear_rng(); }, "rng"},
  };
  for (const Case& c : cases) {
    proto::RobotState bad = good;
    c.edit(bad);
    proto::RobotState before;
    s.robot(2).save(&before);
    const std::string err = s.robot(2).restore(bad);
    EXPECT_NE(err.find(c.reason), std::string::npos) << c.name << ": " << err;
    proto::RobotState after;
    s.robot(2).save(&after);
    EXPECT_TRUE(before.SerializeAsString() == after.SerializeAsString()) << c.name;
  }
}

}  // namespace
}  // namespace swarm::robot
