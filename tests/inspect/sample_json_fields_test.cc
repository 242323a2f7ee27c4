// Every field of every message appears in its JSON (inspect/sample_json.h,
// what `swarm_inspect echo` prints) with its value, and nothing else does.
// The key counts follow the structs' field counts, so a field added to a
// message and not printed fails here. Where the JSON shows a field derived
// (a link's mean latency, an item's age) or adds one, the test says so.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "inspect/sample_json.h"
#include "tests/filled_messages.h"
#include "tests/filled_view.h"

namespace swarm::inspect {
namespace {

using swarm::test::filled_faults;
using swarm::test::filled_frame;
using swarm::test::filled_gossip;
using swarm::test::filled_join;
using swarm::test::filled_lockstep;
using swarm::test::filled_motor;
using swarm::test::filled_report;
using swarm::test::filled_stats;
using swarm::test::filled_status;
using swarm::test::filled_view;
using swarm::test::field_count;

// j[key], failing the test instead of throwing when there is none.
Json field(const Json& j, const std::string& key) {
  if (!j.is_object() || !j.contains(key)) {
    ADD_FAILURE() << "no \"" << key << "\" in " << j.dump();
    return Json();
  }
  return j.at(key);
}

#define EXPECT_FIELD(j, key, value) EXPECT_EQ(field(j, key), Json(value)) << "\"" << key << "\""

TEST(SampleJsonFieldsTest, AFrameShowsEveryField) {
  const Frame f = filled_frame();
  const Json j = to_json(f);
  EXPECT_EQ(j.size(), field_count<Frame>() + 1);  // and the robot count
  EXPECT_FIELD(j, "tick", f.tick);
  EXPECT_FIELD(j, "season", f.season);
  EXPECT_FIELD(j, "robots", f.sensors.size());
  const Json sensors = field(j, "sensors");
  ASSERT_EQ(sensors.size(), f.sensors.size());
  for (size_t i = 0; i < f.sensors.size(); ++i) {
    EXPECT_EQ(sensors[i], Json(std::vector<float>(f.sensors[i].begin(), f.sensors[i].end()))) << i;
  }
  EXPECT_FIELD(j, "plants_eaten", f.plants_eaten);
}

TEST(SampleJsonFieldsTest, AMotorShowsEveryField) {
  const MotorCommand m = filled_motor();
  const Json j = to_json(m);
  EXPECT_EQ(j.size(), field_count<MotorCommand>() - 1 + field_count<Motor>());  // the wheels apart
  EXPECT_FIELD(j, "robot", m.robot_id);
  EXPECT_FIELD(j, "tick", m.tick);
  EXPECT_FIELD(j, "left", m.motor.left);
  EXPECT_FIELD(j, "right", m.motor.right);
  EXPECT_FIELD(j, "reported", m.reported);
}

TEST(SampleJsonFieldsTest, AReportShowsEveryField) {
  const EvaluationReport r = filled_report();
  const Json j = to_json(r);
  EXPECT_EQ(j.size(), field_count<EvaluationReport>());
  EXPECT_FIELD(j, "robot", r.robot_id);
  EXPECT_FIELD(j, "tick", r.tick);
  EXPECT_FIELD(j, "tau", r.tau);
  EXPECT_FIELD(j, "fitness", r.fitness);
  EXPECT_FIELD(j, "plants", r.plants);
  EXPECT_FIELD(j, "is_child", r.is_child);
  EXPECT_FIELD(j, "genome_id", r.genome_id);
  EXPECT_FIELD(j, "parent_a", r.parent_a);
  EXPECT_FIELD(j, "parent_b", r.parent_b);
  EXPECT_FIELD(j, "genome_fitness", r.genome_fitness);
  EXPECT_FIELD(j, "genome_evaluations", r.genome_evaluations);
  EXPECT_FIELD(j, "cache_fill", r.cache_fill);
  EXPECT_FIELD(j, "gossip_sent", r.gossip_sent);
  EXPECT_FIELD(j, "gossip_received", r.gossip_received);
  EXPECT_FIELD(j, "gossip_rejected", r.gossip_rejected);
  EXPECT_FIELD(j, "cache_peers", r.cache_peers);
  EXPECT_FIELD(j, "cache_age_mean", r.cache_age_mean);
}

TEST(SampleJsonFieldsTest, AStatusShowsEveryField) {
  const WorldStatus s = filled_status();
  const Json j = to_json(s);
  EXPECT_EQ(j.size(), field_count<WorldStatus>());
  EXPECT_FIELD(j, "tick", s.tick);
  EXPECT_FIELD(j, "season", s.season);
  EXPECT_FIELD(j, "robots", s.robots);
  EXPECT_FIELD(j, "robots_present", s.robots_present);
  EXPECT_FIELD(j, "plants_eaten_total", s.plants_eaten_total);
  EXPECT_FIELD(j, "collisions_total", s.collisions_total);
  EXPECT_FIELD(j, "reports_total", s.reports_total);
  EXPECT_FIELD(j, "finished", s.finished);
  EXPECT_FIELD(j, "tick_latency_us", s.tick_latency_us);
  EXPECT_FIELD(j, "slowest_robot", s.slowest_robot);
  EXPECT_FIELD(j, "deadlines_missed", s.deadlines_missed);
}

TEST(SampleJsonFieldsTest, AStatusWhoseTickEndedAtTheDeadlineNamesNoSlowestRobot) {
  WorldStatus s = filled_status();
  s.slowest_robot = WorldStatus::kNoRobot;
  EXPECT_TRUE(field(to_json(s), "slowest_robot").is_null());
}

TEST(SampleJsonFieldsTest, ALockstepWindowShowsEveryField) {
  const LockstepWindow w = filled_lockstep();
  const Json j = to_json(w);
  EXPECT_EQ(j.size(), field_count<LockstepWindow>());
  EXPECT_FIELD(j, "tick", w.tick);
  EXPECT_FIELD(j, "ticks", w.ticks);
  EXPECT_FIELD(j, "sum_us", w.sum_us);
  EXPECT_FIELD(j, "max_us", w.max_us);
  EXPECT_FIELD(j, "histogram", w.histogram);
  const Json last = field(j, "last");
  ASSERT_EQ(last.size(), w.last.size());
  for (size_t i = 0; i < w.last.size(); ++i) {
    EXPECT_EQ(last[i].size(), 2u);
    EXPECT_FIELD(last[i], "robot", w.last[i].first);
    EXPECT_FIELD(last[i], "ticks", w.last[i].second);
  }
  EXPECT_FIELD(j, "deadlines_missed", w.deadlines_missed);
  EXPECT_FIELD(j, "robots", w.robots);
  EXPECT_FIELD(j, "present_min", w.present_min);
  EXPECT_FIELD(j, "present_max", w.present_max);
  EXPECT_FIELD(j, "present_last", w.present_last);
}

TEST(SampleJsonFieldsTest, RobotStatsShowEveryFieldOfTheirLinksAndFaults) {
  const RobotStats s = filled_stats();
  const Json j = to_json(s);
  EXPECT_EQ(j.size(), field_count<RobotStats>());
  EXPECT_FIELD(j, "robot", s.robot_id);
  EXPECT_FIELD(j, "tick", s.tick);
  EXPECT_FIELD(j, "evaluations", s.evaluations);
  const Json mind = field(j, "mind");
  EXPECT_EQ(mind.size(), field_count<MindInView>());
  EXPECT_FIELD(mind, "tau", s.mind.tau);
  EXPECT_FIELD(mind, "evaluation_ticks", s.mind.evaluation_ticks);
  EXPECT_FIELD(mind, "evaluation_plants", s.mind.evaluation_plants);
  EXPECT_FIELD(mind, "fitness", s.mind.fitness);
  EXPECT_FIELD(mind, "sigma", s.mind.sigma);
  EXPECT_FIELD(mind, "genome_id", s.mind.genome_id);
  EXPECT_FIELD(mind, "lineage", s.mind.lineage);
  EXPECT_FIELD(j, "cache_fill", s.cache_fill);
  EXPECT_FIELD(j, "radio_dropped", s.radio_dropped);
  const Json links = field(j, "links");
  ASSERT_EQ(links.size(), s.links.size());
  for (size_t i = 0; i < s.links.size(); ++i) {
    SCOPED_TRACE("link " + std::to_string(i));
    const LinkCount& c = s.links[i];
    // latency_n and latency_sum_us show as their mean only.
    EXPECT_EQ(links[i].size(), field_count<LinkCount>() - 1);
    EXPECT_FIELD(links[i], "peer", c.peer);
    EXPECT_FIELD(links[i], "sent", c.sent);
    EXPECT_FIELD(links[i], "received", c.received);
    EXPECT_FIELD(links[i], "lost", c.lost);
    EXPECT_FIELD(links[i], "duplicated", c.duplicated);
    EXPECT_FIELD(links[i], "reordered", c.reordered);
    EXPECT_FIELD(links[i], "latency_mean_us", c.latency_sum_us / static_cast<double>(c.latency_n));
    EXPECT_FIELD(links[i], "latency_max_us", c.latency_max_us);
  }
  const Json rejected = field(j, "rejected");
  EXPECT_EQ(rejected.size(), s.rejected.size());
  for (const auto& [name, n] : s.rejected) EXPECT_FIELD(rejected, name, n);
  const FaultCounters f = filled_faults();
  const Json faults = field(j, "faults");
  EXPECT_EQ(faults.size(), field_count<FaultCounters>());
  EXPECT_FIELD(faults, "sent", f.sent);
  EXPECT_FIELD(faults, "dropped_loss", f.dropped_loss);
  EXPECT_FIELD(faults, "dropped_down", f.dropped_down);
  EXPECT_FIELD(faults, "dropped_partition", f.dropped_partition);
  EXPECT_FIELD(faults, "duplicated", f.duplicated);
  EXPECT_FIELD(faults, "forwarded", f.forwarded);
  EXPECT_FIELD(faults, "delivered", f.delivered);
  EXPECT_FIELD(faults, "reordered", f.reordered);
}

TEST(SampleJsonFieldsTest, AJoinShowsEveryFieldAndAskingForAnyIdSaysSo) {
  const JoinSample s = filled_join();
  const Json j = join_json(s.nonce, s.robot_id, s.ready);
  EXPECT_EQ(j.size(), field_count<JoinSample>());
  EXPECT_FIELD(j, "nonce", s.nonce);
  EXPECT_FIELD(j, "robot", s.robot_id);
  EXPECT_FIELD(j, "ready", s.ready);
  EXPECT_FIELD(join_json(s.nonce, 0xFFFFFFFFu, s.ready), "robot", "any");
}

TEST(SampleJsonFieldsTest, GossipShowsEveryFieldOfItsItemsAndGenomes) {
  const GossipMessage m = filled_gossip();
  const uint32_t incarnation = 0x9001;
  const uint64_t seq = 0x9'0000'0002;
  const int64_t sent_ns = 0x9'0000'0003;
  const Json j = gossip_json(m, incarnation, seq, sent_ns, true);
  EXPECT_EQ(j.size(), field_count<GossipMessage>() + 3);  // and the radio's 3 stamps
  EXPECT_FIELD(j, "kind", "reply");
  EXPECT_FIELD(j, "from", m.sender);
  EXPECT_FIELD(j, "to", m.destination);
  EXPECT_FIELD(j, "exchange", m.exchange_id);
  EXPECT_FIELD(j, "sent_tick", m.sent_tick);
  EXPECT_FIELD(j, "incarnation", incarnation);
  EXPECT_FIELD(j, "seq", seq);
  EXPECT_FIELD(j, "sent_ns", sent_ns);
  const Json items = field(j, "items");
  ASSERT_EQ(items.size(), m.items.size());
  for (size_t i = 0; i < m.items.size(); ++i) {
    SCOPED_TRACE("item " + std::to_string(i));
    const CacheItem& it = m.items[i];
    EXPECT_EQ(items[i].size(), field_count<CacheItem>());
    EXPECT_FIELD(items[i], "robot", it.robot_id);
    // The timestamp shows as the item's age when sent.
    EXPECT_FIELD(items[i], "age", m.sent_tick - it.timestamp);
    const Json genomes = field(items[i], "genomes");
    ASSERT_EQ(genomes.size(), it.population.size());
    for (size_t k = 0; k < it.population.size(); ++k) {
      SCOPED_TRACE("genome " + std::to_string(k));
      const GenomeRecord& g = it.population[k];
      EXPECT_EQ(genomes[k].size(), field_count<GenomeRecord>());
      EXPECT_FIELD(genomes[k], "id", g.id);
      EXPECT_FIELD(genomes[k], "parent_a", g.parent_a);
      EXPECT_FIELD(genomes[k], "parent_b", g.parent_b);
      EXPECT_FIELD(genomes[k], "lineage", g.lineage);
      EXPECT_FIELD(genomes[k], "fitness", g.fitness);
      EXPECT_FIELD(genomes[k], "evaluations", g.evaluations);
      EXPECT_FIELD(genomes[k], "genes", g.genes);
    }
  }
  EXPECT_FIELD(gossip_json(GossipMessage{}, 0, 0, 0, false), "kind", "request");
}

TEST(SampleJsonFieldsTest, AViewShowsEveryFieldOfItsShapeBodiesAndMinds) {
  const ArenaView v = filled_view(true);
  const Json j = to_json(v);
  EXPECT_EQ(j.size(), field_count<ArenaView>());
  EXPECT_FIELD(j, "tick", v.tick);
  EXPECT_FIELD(j, "season", v.season);
  const Json shape = field(j, "shape");
  EXPECT_EQ(shape.size(), field_count<ArenaShape>());
  EXPECT_FIELD(shape, "width", v.shape.width);
  EXPECT_FIELD(shape, "height", v.shape.height);
  EXPECT_FIELD(shape, "boxes", v.shape.boxes);
  EXPECT_FIELD(shape, "walls", v.shape.walls);
  EXPECT_FIELD(shape, "robot_diameter", v.shape.robot_diameter);
  EXPECT_FIELD(shape, "plant_radius", v.shape.plant_radius);
  EXPECT_FIELD(shape, "proximity_range", v.shape.proximity_range);
  EXPECT_FIELD(shape, "plant_ray_range", v.shape.plant_ray_range);
  EXPECT_FIELD(shape, "smell_range", v.shape.smell_range);
  const Json bodies = field(j, "bodies");
  ASSERT_EQ(bodies.size(), v.bodies.size());
  for (size_t i = 0; i < v.bodies.size(); ++i) {
    SCOPED_TRACE("body " + std::to_string(i));
    const BodyInView& b = v.bodies[i];
    EXPECT_EQ(bodies[i].size(), field_count<BodyInView>());
    EXPECT_FIELD(bodies[i], "x", b.x);
    EXPECT_FIELD(bodies[i], "y", b.y);
    EXPECT_FIELD(bodies[i], "heading", b.heading);
    EXPECT_FIELD(bodies[i], "left", b.left);
    EXPECT_FIELD(bodies[i], "right", b.right);
    EXPECT_FIELD(bodies[i], "collided", b.collided);
    EXPECT_FIELD(bodies[i], "collisions", b.collisions);
    EXPECT_FIELD(bodies[i], "plants_eaten", b.plants_eaten);
  }
  EXPECT_FIELD(j, "plants", v.plants);
  const Json minds = field(j, "minds");
  ASSERT_EQ(minds.size(), v.minds.size());
  for (size_t i = 0; i < v.minds.size(); ++i) {
    SCOPED_TRACE("mind " + std::to_string(i));
    const MindInView& m = v.minds[i];
    EXPECT_EQ(minds[i].size(), field_count<MindInView>());
    EXPECT_FIELD(minds[i], "tau", m.tau);
    EXPECT_FIELD(minds[i], "evaluation_ticks", m.evaluation_ticks);
    EXPECT_FIELD(minds[i], "evaluation_plants", m.evaluation_plants);
    EXPECT_FIELD(minds[i], "fitness", m.fitness);
    EXPECT_FIELD(minds[i], "sigma", m.sigma);
    EXPECT_FIELD(minds[i], "genome_id", m.genome_id);
    EXPECT_FIELD(minds[i], "lineage", m.lineage);
  }
}

}  // namespace
}  // namespace swarm::inspect
