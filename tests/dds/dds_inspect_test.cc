// The inspector's DDS edge in one process: it flags what fails the swarm's
// checks instead of dropping it, sees the radio's stamps, and a replayed
// sample decodes to what was recorded. Each test has domains of its own.
#include "dds/dds_inspector.h"
#include "dds/dds_replayer.h"

#include <gtest/gtest.h>

#include <thread>

#include "dds/dds_bus.h"
#include "dds/dds_radio.h"
#include "util/wall_clock.h"
#include "dds_test_util.h"
#include "swarm_dds.h"

namespace swarm::dds {
namespace {

using testing::eventually;

InspectDef inspect_def(uint32_t domain, std::vector<std::string> topics, bool keep_cdr = false) {
  InspectDef d;
  d.domain = domain;
  d.topics = std::move(topics);
  d.keep_cdr = keep_cdr;
  return d;
}

BusDef world_def(uint32_t domain) {
  BusDef d;
  d.domain = domain;
  d.robots = 3;
  d.listeners = false;
  return d;
}

WorldStatus good_status(uint64_t tick) {
  WorldStatus s;
  s.tick = tick;
  s.robots = 3;
  s.robots_present = 3;
  s.tick_latency_us = 120;
  s.slowest_robot = 2;
  return s;
}

TEST(DdsInspectTest, AHostileSampleIsFlaggedNotDropped) {
  DdsInspector insp(inspect_def(166, {"swarm_status"}));
  DdsBus world(Role::kWorld, world_def(166));
  WorldStatus bad = good_status(1);
  bad.robots_present = 9;  // more present than there are
  std::vector<InspectedSample> got;
  const auto seen = [&](bool hostile) {
    for (const auto& s : got) {
      if (s.why.empty() != !hostile) continue;
      return true;
    }
    return false;
  };
  ASSERT_TRUE(eventually(
      [&] {
        world.publish(good_status(0));
        world.publish(bad);
        insp.poll(DDS_MSECS(50), [&](const InspectedSample& s) { got.push_back(s); });
      },
      [&] { return seen(true) && seen(false); }));
  for (const auto& s : got) {
    EXPECT_EQ(s.topic, "swarm_status");
    EXPECT_GT(s.bytes, 4u);
    if (s.why.empty()) {
      const auto* st = std::get_if<WorldStatus>(&s.message);
      ASSERT_NE(st, nullptr);
      EXPECT_EQ(st->tick_latency_us, 120u);
      EXPECT_EQ(st->slowest_robot, 2u);
    } else {
      EXPECT_EQ(s.why, "status with more robots present than robots");
      EXPECT_TRUE(std::holds_alternative<std::monostate>(s.message));
    }
  }
}

TEST(DdsInspectTest, GossipCarriesTheRadiosNumbersAndTheReceiverCountsThem) {
  DdsInspector insp(inspect_def(168, {"swarm_gossip"}));
  RadioDef rd;
  rd.domain = radio_domain(168);
  DdsRadio r0(0, rd), r1(1, rd);
  GossipMessage m;
  m.sender = 0;
  m.destination = 1;
  std::vector<GossipMessage> in;
  std::vector<GossipSample> sniffed;
  ASSERT_TRUE(eventually(
      [&] {
        r0.send(m, 1);
        r1.receive(1, 1, in);
        insp.poll(DDS_MSECS(20), [&](const InspectedSample& s) {
          if (auto* g = std::get_if<GossipSample>(&s.message)) sniffed.push_back(*g);
        });
      },
      [&] { return !in.empty() && !sniffed.empty(); }));
  EXPECT_GE(sniffed.front().seq, 1u);
  EXPECT_GT(sniffed.front().sent_ns, 0);
  EXPECT_EQ(sniffed.front().msg.destination, 1u);
  // More may have come since the last receive(); none beyond what was sent.
  const auto links = r1.links();
  ASSERT_EQ(links.size(), 1u);
  EXPECT_EQ(links[0].peer, 0u);
  EXPECT_GE(links[0].received, in.size());
  EXPECT_LE(links[0].received, r0.links().at(0).sent);
  EXPECT_EQ(links[0].duplicated, 0u);
}

// The CDR of a world status of `tick` as a recorder on `domain` took it
// ("" if none came).
std::string recorded_status(uint32_t domain, uint64_t tick) {
  DdsInspector recorder(inspect_def(domain, {"swarm_status"}, /*keep_cdr=*/true));
  DdsBus world(Role::kWorld, world_def(domain));
  std::string cdr;
  eventually(
      [&] {
        world.publish(good_status(tick));
        recorder.poll(DDS_MSECS(50), [&](const InspectedSample& s) { cdr = s.cdr; });
      },
      [&] { return !cdr.empty(); });
  return cdr;
}

TEST(DdsInspectTest, AReplayedSampleDecodesToWhatWasRecorded) {
  const std::string cdr = recorded_status(170, 42);
  ASSERT_FALSE(cdr.empty());
  DdsInspector viewer(inspect_def(172, {"swarm_status"}));
  DdsReplayer replay(172, NetworkDef{}, {"swarm_status"});
  EXPECT_NE(replay.write("swarm_report", cdr, DDS_SECS(5)), "");  // not a replayed topic
  std::optional<WorldStatus> back;
  ASSERT_TRUE(eventually(
      [&] {
        ASSERT_EQ(replay.write("swarm_status", cdr, DDS_SECS(5)), "");
        viewer.poll(DDS_MSECS(50), [&](const InspectedSample& s) {
          if (auto* st = std::get_if<WorldStatus>(&s.message)) back = *st;
        });
      },
      [&] { return back.has_value(); }));
  EXPECT_EQ(back->tick, 42u);
  EXPECT_EQ(back->tick_latency_us, 120u);
  EXPECT_EQ(replay.write("swarm_status", "nonsense", DDS_SECS(5)), "a swarm_status sample that does not deserialize");
}

// What a robot's writer says for another robot is flagged with the reason
// the world and the monitor drop it for; its own passes.
TEST(DdsInspectTest, ASampleForAnotherRobotThanItsWritersPartitionIsFlagged) {
  DdsInspector viewer(inspect_def(171, {"swarm_report"}));
  BusDef one = world_def(171);
  one.robot_id = 1;
  DdsBus robot(Role::kRobot, one);
  const EvaluationReport mine = testing::report_of(1), theirs = testing::report_of(2);
  std::vector<std::string> flagged;
  bool own = false;
  ASSERT_TRUE(eventually(
      [&] {
        robot.publish(theirs);
        robot.publish(mine);
        viewer.poll(DDS_MSECS(50), [&](const InspectedSample& s) {
          if (!s.why.empty()) flagged.push_back(s.why);
          if (auto* r = std::get_if<EvaluationReport>(&s.message)) own = own || r->robot_id == 1;
        });
      },
      [&] { return own && !flagged.empty(); }));
  for (const auto& why : flagged) EXPECT_EQ(why, "for robot 2 from a writer in robot 1's partition");
}

// The replayer learns each topic's type by writing a zero sample to a
// reader of its own. A watcher of every run (no --run: every partition)
// must never see it: a zero report reads as one "with tau 0". The watcher
// is in the same process, so it matches the probe at once; the replayed
// status comes after the probe, so the watcher has the probe's by then.
TEST(DdsInspectTest, AWatcherOfEveryRunNeverSeesTheReplayersTypeProbe) {
  const std::string cdr = recorded_status(170, 9);
  ASSERT_FALSE(cdr.empty());
  DdsInspector viewer(inspect_def(165, {"swarm_status", "swarm_report"}));
  DdsReplayer replay(165, NetworkDef{}, {"swarm_status", "swarm_report"});
  std::vector<std::string> seen;
  bool status = false;
  ASSERT_TRUE(eventually(
      [&] {
        ASSERT_EQ(replay.write("swarm_status", cdr, DDS_SECS(5)), "");
        viewer.poll(DDS_MSECS(50), [&](const InspectedSample& s) {
          if (auto* st = std::get_if<WorldStatus>(&s.message); st && st->tick == 9) {
            status = true;
          } else {
            seen.push_back(s.topic + ": " + s.why);
          }
        });
      },
      [&] { return status; }));
  EXPECT_EQ(seen, std::vector<std::string>{});
}

// A reliable reader whose history is full blocks the replay's writer: the
// replay waits for it (past the writer's 100 ms of blocking) and, when it
// takes nothing for the whole patience, says so instead of going on as if
// the sample were written.
TEST(DdsInspectTest, AReplayWaitsForALaggingReliableReaderAndThenSaysSo) {
  const std::string cdr = recorded_status(140, 7);
  ASSERT_FALSE(cdr.empty());
  DdsReplayer replay(142, NetworkDef{}, {"swarm_status"});
  // A reader in the replayer's own domain (local delivery): keep-all, room
  // for two samples, and nobody takes them.
  const dds_entity_t p = dds_create_participant(142, nullptr, nullptr);
  ASSERT_GT(p, 0);
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  const dds_entity_t t = dds_create_topic(p, &swarm_dds_WorldStatus_desc, "swarm_status", q, nullptr);
  dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_resource_limits(q, 2, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  const dds_entity_t r = dds_create_reader(p, t, q, nullptr);
  dds_delete_qos(q);
  ASSERT_GT(r, 0);
  ASSERT_TRUE(eventually([] {}, [&] { return replay.matched("swarm_status") > 0; }));
  ASSERT_EQ(replay.write("swarm_status", cdr, DDS_SECS(5)), "");
  ASSERT_EQ(replay.write("swarm_status", cdr, DDS_SECS(5)), "");
  // The third waits for room; a thread makes it once the write is under way.
  std::thread taker([&] {
    void* buf[1] = {nullptr};
    dds_sample_info_t info;
    while (dds_take(r, buf, &info, 1, 1) == 0) std::this_thread::yield();
    dds_return_loan(r, buf, 1);
  });
  EXPECT_EQ(replay.write("swarm_status", cdr, DDS_SECS(30)), "");
  taker.join();
  // Full again and nobody takes: it gives up after its patience, which is
  // longer than one blocked write.
  const int64_t t0 = util::wall_ns();
  EXPECT_EQ(replay.write("swarm_status", cdr, DDS_MSECS(500)), "dds_writecdr(swarm_status): Timeout");
  EXPECT_GE(util::wall_ns() - t0, DDS_MSECS(500));
  dds_delete(p);
}

// More endpoints than one batch of the built-in readers (64): every one is
// listed, once, and the call returns (a read in a loop never would).
TEST(DdsInspectTest, DiscoveryListsEveryEndpointOfALargeSwarm) {
  DdsInspector insp(inspect_def(174, {}));
  RadioDef rd;
  rd.domain = radio_domain(174);
  rd.writers = GossipWriters::kAll;  // a writer per peer
  for (uint32_t p = 1; p <= 80; ++p) rd.peers.push_back(p);
  rd.max_writers = 80;
  DdsRadio radio(0, rd);  // 80 gossip writers and a reader
  size_t gossip_writers = 0;
  ASSERT_TRUE(eventually(
      [&] {
        gossip_writers = 0;
        for (const auto& e : insp.endpoints()) gossip_writers += e.writer && e.topic == "swarm_gossip";
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      },
      [&] { return gossip_writers == 80; }));
  EXPECT_EQ(gossip_writers, 80u);
}

}  // namespace
}  // namespace swarm::dds
