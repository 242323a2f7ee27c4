#include "inspect/views.h"

#include <gtest/gtest.h>

namespace swarm::inspect {
namespace {

InspectedSample sample(const std::string& topic, Decoded m, uint32_t bytes = 100) {
  InspectedSample s;
  s.topic = topic;
  s.bytes = bytes;
  s.message = std::move(m);
  return s;
}

InspectedSample report(uint32_t robot, std::vector<uint32_t> peers, double fitness = 1.5) {
  EvaluationReport r;
  r.robot_id = robot;
  r.fitness = fitness;
  r.cache_peers = std::move(peers);
  r.cache_age_mean = 10.0 * (robot + 1);
  return sample("swarm_report", r);
}

TEST(ViewsTest, AHostileSampleIsSaidOnceAndCountedEveryTime) {
  Views v({"swarm_report"});
  InspectedSample bad;
  bad.topic = "swarm_report";
  bad.why = "fitness out of range";
  EXPECT_TRUE(v.on_sample(bad, 0.1));
  EXPECT_FALSE(v.on_sample(bad, 0.2));
  EXPECT_FALSE(v.on_sample(report(1, {}), 0.3));
  EXPECT_EQ(v.hostile, 2u);
  EXPECT_EQ(to_json(bad, false), (Json{{"hostile", "fitness out of range"}}));
  const auto rows = rate_rows(v, 1.0);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0]["topic"], "swarm_report");
  EXPECT_EQ(rows[0]["samples"], 3);
  EXPECT_EQ(rows[0]["hostile"], 2);
  EXPECT_TRUE(v.reports.count(1));
}

TEST(ViewsTest, RobotRowsJoinStatsReportsAndLinks) {
  Views v({"swarm_lockstep", "swarm_report", "swarm_robot_stats"});
  LockstepWindow w;
  w.tick = 1000;
  w.robots = 6;
  v.on_sample(sample("swarm_lockstep", w), 0.5);
  RobotStats st;
  st.robot_id = 3;
  st.tick = 990;
  st.evaluations = 7;
  st.mind.tau = 256;
  st.links = {LinkCount{.peer = 5, .sent = 1, .received = 2}};
  v.on_sample(sample("swarm_robot_stats", st), 0.2);  // counts during the watch: from here on
  st.links = {LinkCount{.peer = 5, .sent = 5, .received = 11, .lost = 1}};
  st.rejected = {{"age", 2}};
  v.on_sample(sample("swarm_robot_stats", st), 1.0);
  v.on_sample(report(5, {3}, 2.5), 1.5);
  const auto rows = robot_rows(v, 2.0);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0]["robot"], 3);
  EXPECT_EQ(rows[0]["present"], true);
  EXPECT_EQ(rows[0]["behind"], 10);
  EXPECT_EQ(rows[0]["tau"], 256);
  EXPECT_EQ(rows[0]["rejected"]["age"], 2);
  EXPECT_EQ(rows[0]["gossip_in"], 9);  // robot 3 received 9 from 5 during the watch
  EXPECT_EQ(rows[0]["gossip_out"], 4);
  EXPECT_EQ(rows[0]["gossip_lost"], 1);
  EXPECT_TRUE(rows[0]["fitness"].is_null());
  EXPECT_EQ(rows[1]["robot"], 5);
  EXPECT_EQ(rows[1]["present"], false);  // no stats from it
  EXPECT_EQ(rows[1]["fitness"], 2.5);
  // Its stats 3 s old, robot 3 is no longer present.
  EXPECT_EQ(robot_rows(v, 4.5)[0]["present"], false);
}

TEST(ViewsTest, TheOverlayIsOneComponentOnlyWhenEveryRobotCanReachEveryOther) {
  Views ring({"swarm_report"});
  for (uint32_t i = 0; i < 4; ++i) ring.on_sample(report(i, {(i + 1) % 4}), 0.1 * i);
  Json g = gossip_summary(ring);
  EXPECT_EQ(g["robots_reporting"], 4);
  EXPECT_EQ(g["components"], 1);
  EXPECT_EQ(g["largest"], 4);
  EXPECT_EQ(g["min_in_degree"], 1);
  EXPECT_DOUBLE_EQ(g["item_age_mean"].get<double>(), 25.0);
  EXPECT_NE(overlay_dot(ring).find("  3 -> 0;\n"), std::string::npos);

  Views chain({"swarm_report"});
  for (uint32_t i = 0; i < 3; ++i) chain.on_sample(report(i, {i + 1}), 0.0);
  chain.on_sample(report(3, {}), 0.0);
  g = gossip_summary(chain);
  EXPECT_EQ(g["components"], 4);
  EXPECT_EQ(g["min_in_degree"], 0);
}

TEST(ViewsTest, GossipIsAboutItsSender) {
  GossipSample g;
  g.msg.sender = 7;
  g.msg.destination = 2;
  g.seq = 41;
  const auto s = sample("swarm_gossip", g);
  EXPECT_EQ(robot_of(s), 7);
  EXPECT_EQ(to_json(s, false)["seq"], 41);
  EXPECT_EQ(robot_of(sample("swarm_frame", Frame{})), -1);
}

TEST(ViewsTest, LsNamesTheRobotOfEachProcessAndFlagsAWriterWithoutReaders) {
  ParticipantInfo body{.domain = 10, .guid = "b", .swarm = true,
                       .identity = {.role = "robot", .robot = -1, .host = "h", .pid = 42, .process = "robot_node"}};
  ParticipantInfo radio = body;
  radio.domain = 11;
  radio.guid = "r";
  radio.identity.robot = 4;
  ParticipantInfo other;
  other.domain = 10;
  other.guid = "x";
  EndpointInfo w;
  w.domain = 10;
  w.writer = true;
  w.guid = "w1";
  w.participant_guid = "b";
  w.topic = "swarm_report";
  w.type = "swarm_dds::EvaluationReport";
  w.reliable = true;
  bool any = false;
  const auto rows = ls_rows({body, radio, other}, {w}, &any);
  EXPECT_TRUE(any);
  std::map<std::string, int> kinds;
  for (const auto& r : rows) ++kinds[r["kind"].get<std::string>()];
  EXPECT_EQ(kinds["participant"], 3);
  EXPECT_EQ(kinds["writer"], 1);
  EXPECT_EQ(kinds["topic"], 1);
  EXPECT_EQ(kinds["problem"], 1);
  for (const auto& r : rows) {
    if (r["kind"] == "participant" && r["guid"] == "b") {
      EXPECT_EQ(r["robot"], 4);
    }
    if (r["kind"] == "participant" && r["guid"] == "x") {
      EXPECT_TRUE(r["role"].is_null());
    }
    if (r["kind"] == "writer") {
      EXPECT_EQ(r["robot"], 4);
    }
    if (r["kind"] == "problem") {
      EXPECT_EQ(r["problem"], "no reader");
    }
  }
  any = true;
  ls_rows({other}, {}, &any);
  EXPECT_FALSE(any);
}

}  // namespace
}  // namespace swarm::inspect
