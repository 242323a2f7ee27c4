#pragma once
// Every message with every field set to a value of its own, and a
// field-by-field comparison, for the codec round trips (tests/dds/wire_*,
// tests/robot_node/state_codec_test.cc, tests/inspect/sample_json_fields_test.cc).
//
// Why each value is what it is: no field keeps its default, so a codec that
// forgets a field gives it back changed; no two fields share a value, so one
// that swaps two is caught; 64-bit fields hold values above 2^32 and
// floating fields fractions (exact in binary), so a codec that narrows is
// caught. Every value passes the wire's checks for a swarm of kRobots.
// The field counts stop the build when a message grows (tests/field_count.h).

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/gossip.h"
#include "core/inspected.h"
#include "core/messages.h"
#include "tests/field_count.h"

namespace swarm::test {

// The swarm the filled messages come from: every robot id below it.
inline constexpr uint32_t kRobots = 5;

SWARM_EXPECT_FIELDS(Frame, 4);
inline Frame filled_frame() {
  Frame f;
  f.tick = 0x1'0000'0011;
  f.season = 2;
  f.sensors.resize(3);
  for (size_t i = 0; i < f.sensors.size(); ++i) {
    // 1/64 .. 33/64: in [0, 1] as the wire demands, and each its own.
    for (int k = 0; k < kSensorCount; ++k) f.sensors[i][k] = static_cast<float>(i * kSensorCount + k + 1) / 64.0f;
  }
  f.plants_eaten = {17, 23, 1000};
  return f;
}
inline void expect_same(const Frame& got, const Frame& want) {
  EXPECT_EQ(got.tick, want.tick);
  EXPECT_EQ(got.season, want.season);
  EXPECT_EQ(got.sensors, want.sensors);
  EXPECT_EQ(got.plants_eaten, want.plants_eaten);
}

SWARM_EXPECT_FIELDS(Motor, 2);
SWARM_EXPECT_FIELDS(MotorCommand, 4);
inline MotorCommand filled_motor() {
  MotorCommand m;
  m.robot_id = 4;
  m.tick = 0x2'0000'0021;
  m.motor = Motor{-0.375f, 0.625f};
  m.reported = true;
  return m;
}
inline void expect_same(const MotorCommand& got, const MotorCommand& want) {
  EXPECT_EQ(got.robot_id, want.robot_id);
  EXPECT_EQ(got.tick, want.tick);
  EXPECT_EQ(got.motor.left, want.motor.left);
  EXPECT_EQ(got.motor.right, want.motor.right);
  EXPECT_EQ(got.reported, want.reported);
}

SWARM_EXPECT_FIELDS(EvaluationReport, 17);
inline EvaluationReport filled_report() {
  EvaluationReport r;
  r.robot_id = 3;
  r.tick = 0x3'0000'0031;
  r.tau = 257;
  r.fitness = 12.5;
  r.plants = 33;
  r.is_child = true;
  r.genome_id = (uint64_t{3} << 40) | 9;
  r.parent_a = (uint64_t{1} << 40) | 2;
  r.parent_b = (uint64_t{2} << 40) | 4;
  r.genome_fitness = 11.25;
  r.genome_evaluations = 6;
  r.cache_fill = 19;
  r.gossip_sent = 0x1'0000'0101;
  r.gossip_received = 0x1'0000'0202;
  r.gossip_rejected = 0x1'0000'0303;
  r.cache_peers = {0, 2, 4, 1};
  r.cache_age_mean = 41.75;
  return r;
}
inline void expect_same(const EvaluationReport& got, const EvaluationReport& want) {
  EXPECT_EQ(got.robot_id, want.robot_id);
  EXPECT_EQ(got.tick, want.tick);
  EXPECT_EQ(got.tau, want.tau);
  EXPECT_EQ(got.fitness, want.fitness);
  EXPECT_EQ(got.plants, want.plants);
  EXPECT_EQ(got.is_child, want.is_child);
  EXPECT_EQ(got.genome_id, want.genome_id);
  EXPECT_EQ(got.parent_a, want.parent_a);
  EXPECT_EQ(got.parent_b, want.parent_b);
  EXPECT_EQ(got.genome_fitness, want.genome_fitness);
  EXPECT_EQ(got.genome_evaluations, want.genome_evaluations);
  EXPECT_EQ(got.cache_fill, want.cache_fill);
  EXPECT_EQ(got.gossip_sent, want.gossip_sent);
  EXPECT_EQ(got.gossip_received, want.gossip_received);
  EXPECT_EQ(got.gossip_rejected, want.gossip_rejected);
  EXPECT_EQ(got.cache_peers, want.cache_peers);
  EXPECT_EQ(got.cache_age_mean, want.cache_age_mean);
}

SWARM_EXPECT_FIELDS(WorldStatus, 11);
inline WorldStatus filled_status() {
  WorldStatus s;
  s.tick = 0x4'0000'0041;
  s.season = 3;
  s.robots = kRobots;
  s.robots_present = 4;
  s.plants_eaten_total = 0x1'0000'0402;
  s.collisions_total = 0x1'0000'0403;
  s.reports_total = 0x1'0000'0404;
  s.finished = true;
  s.tick_latency_us = 0x1'0000'0405;
  s.slowest_robot = 2;
  s.deadlines_missed = 0x1'0000'0406;
  return s;
}
inline void expect_same(const WorldStatus& got, const WorldStatus& want) {
  EXPECT_EQ(got.tick, want.tick);
  EXPECT_EQ(got.season, want.season);
  EXPECT_EQ(got.robots, want.robots);
  EXPECT_EQ(got.robots_present, want.robots_present);
  EXPECT_EQ(got.plants_eaten_total, want.plants_eaten_total);
  EXPECT_EQ(got.collisions_total, want.collisions_total);
  EXPECT_EQ(got.reports_total, want.reports_total);
  EXPECT_EQ(got.finished, want.finished);
  EXPECT_EQ(got.tick_latency_us, want.tick_latency_us);
  EXPECT_EQ(got.slowest_robot, want.slowest_robot);
  EXPECT_EQ(got.deadlines_missed, want.deadlines_missed);
}

SWARM_EXPECT_FIELDS(LockstepWindow, 11);
inline LockstepWindow filled_lockstep() {
  LockstepWindow w;
  w.tick = 0x5'0000'0051;
  w.ticks = 0x1'0000'0502;
  w.sum_us = 0x1'0000'0503;
  w.max_us = 0x1'0000'0504;
  for (int k = 0; k < LockstepWindow::kBuckets; ++k) w.histogram[k] = 0x2'0000'0000 + 100 + k;
  w.last = {{1, 0x1'0000'0505}, {3, 0x1'0000'0506}};
  w.deadlines_missed = 0x1'0000'0507;
  w.robots = kRobots;
  w.present_min = 2;
  w.present_max = 4;
  w.present_last = 3;
  return w;
}
inline void expect_same(const LockstepWindow& got, const LockstepWindow& want) {
  EXPECT_EQ(got.tick, want.tick);
  EXPECT_EQ(got.ticks, want.ticks);
  EXPECT_EQ(got.sum_us, want.sum_us);
  EXPECT_EQ(got.max_us, want.max_us);
  EXPECT_EQ(got.histogram, want.histogram);
  EXPECT_EQ(got.last, want.last);
  EXPECT_EQ(got.deadlines_missed, want.deadlines_missed);
  EXPECT_EQ(got.robots, want.robots);
  EXPECT_EQ(got.present_min, want.present_min);
  EXPECT_EQ(got.present_max, want.present_max);
  EXPECT_EQ(got.present_last, want.present_last);
}

SWARM_EXPECT_FIELDS(LinkCount, 9);
// Link `k` of a robot's stats: every count its own (k spreads them apart).
inline LinkCount filled_link(uint32_t peer, uint64_t k) {
  LinkCount c;
  c.peer = peer;
  c.sent = 0x1'0000'0000 + k * 100 + 1;
  c.received = 0x1'0000'0000 + k * 100 + 2;
  c.lost = 0x1'0000'0000 + k * 100 + 3;
  c.duplicated = 0x1'0000'0000 + k * 100 + 4;
  c.reordered = 0x1'0000'0000 + k * 100 + 5;
  c.latency_n = 0x1'0000'0000 + k * 100 + 6;
  c.latency_sum_us = 1000.5 + static_cast<double>(k);
  c.latency_max_us = 20.25 + static_cast<double>(k);
  return c;
}
inline void expect_same(const LinkCount& got, const LinkCount& want) {
  EXPECT_EQ(got.peer, want.peer);
  EXPECT_EQ(got.sent, want.sent);
  EXPECT_EQ(got.received, want.received);
  EXPECT_EQ(got.lost, want.lost);
  EXPECT_EQ(got.duplicated, want.duplicated);
  EXPECT_EQ(got.reordered, want.reordered);
  EXPECT_EQ(got.latency_n, want.latency_n);
  EXPECT_EQ(got.latency_sum_us, want.latency_sum_us);
  EXPECT_EQ(got.latency_max_us, want.latency_max_us);
}

SWARM_EXPECT_FIELDS(FaultCounters, 8);
inline FaultCounters filled_faults() {
  FaultCounters f;
  f.sent = 0x1'0000'0701;
  f.dropped_loss = 0x1'0000'0702;
  f.dropped_down = 0x1'0000'0703;
  f.dropped_partition = 0x1'0000'0704;
  f.duplicated = 0x1'0000'0705;
  f.forwarded = 0x1'0000'0706;
  f.delivered = 0x1'0000'0707;
  f.reordered = 0x1'0000'0708;
  return f;
}
inline void expect_same(const FaultCounters& got, const FaultCounters& want) {
  EXPECT_EQ(got.sent, want.sent);
  EXPECT_EQ(got.dropped_loss, want.dropped_loss);
  EXPECT_EQ(got.dropped_down, want.dropped_down);
  EXPECT_EQ(got.dropped_partition, want.dropped_partition);
  EXPECT_EQ(got.duplicated, want.duplicated);
  EXPECT_EQ(got.forwarded, want.forwarded);
  EXPECT_EQ(got.delivered, want.delivered);
  EXPECT_EQ(got.reordered, want.reordered);
}

SWARM_EXPECT_FIELDS(MindInView, 7);
inline MindInView filled_mind() {
  MindInView m;
  m.tau = 513;
  m.evaluation_ticks = 511;
  m.evaluation_plants = 7;
  m.fitness = 9.375;
  m.sigma = 0.0625;
  m.genome_id = (uint64_t{2} << 40) | 0x606;
  m.lineage = (uint64_t{4} << 40) | 0x607;
  return m;
}
inline void expect_same(const MindInView& got, const MindInView& want) {
  EXPECT_EQ(got.tau, want.tau);
  EXPECT_EQ(got.evaluation_ticks, want.evaluation_ticks);
  EXPECT_EQ(got.evaluation_plants, want.evaluation_plants);
  EXPECT_EQ(got.fitness, want.fitness);
  EXPECT_EQ(got.sigma, want.sigma);
  EXPECT_EQ(got.genome_id, want.genome_id);
  EXPECT_EQ(got.lineage, want.lineage);
}

SWARM_EXPECT_FIELDS(RobotStats, 9);
inline RobotStats filled_stats() {
  RobotStats s;
  s.robot_id = 2;
  s.tick = 0x6'0000'0061;
  s.evaluations = 0x1'0000'0602;
  s.mind = filled_mind();
  s.cache_fill = 18;
  s.radio_dropped = 0x1'0000'0603;
  s.links = {filled_link(1, 1), filled_link(4, 2)};
  s.rejected = {{"genes out of range", 0x1'0000'0604}, {"stale item", 0x1'0000'0605}};
  s.faults = filled_faults();
  return s;
}
inline void expect_same(const RobotStats& got, const RobotStats& want) {
  EXPECT_EQ(got.robot_id, want.robot_id);
  EXPECT_EQ(got.tick, want.tick);
  EXPECT_EQ(got.evaluations, want.evaluations);
  expect_same(got.mind, want.mind);
  EXPECT_EQ(got.cache_fill, want.cache_fill);
  EXPECT_EQ(got.radio_dropped, want.radio_dropped);
  ASSERT_EQ(got.links.size(), want.links.size());
  for (size_t i = 0; i < want.links.size(); ++i) {
    SCOPED_TRACE("link " + std::to_string(i));
    expect_same(got.links[i], want.links[i]);
  }
  EXPECT_EQ(got.rejected, want.rejected);
  expect_same(got.faults, want.faults);
}

SWARM_EXPECT_FIELDS(GenomeRecord, 7);
// Genome `k` of a message: ids, parents, genes and fitness its own.
inline GenomeRecord filled_genome(uint64_t k) {
  GenomeRecord g;
  g.id = (k << 40) | 0x801;
  g.parent_a = (k << 40) | 0x802;
  g.parent_b = (k << 40) | 0x803;
  g.lineage = (k << 40) | 0x804;
  g.genes = {0.5 + k, -1.25 - k, 0.0078125 * (k + 1), 3.75 + k, 0.125 * (k + 2)};
  g.fitness = 7.5 + k;
  g.evaluations = static_cast<uint32_t>(10 + k);
  return g;
}
inline void expect_same(const GenomeRecord& got, const GenomeRecord& want) {
  EXPECT_EQ(got.id, want.id);
  EXPECT_EQ(got.parent_a, want.parent_a);
  EXPECT_EQ(got.parent_b, want.parent_b);
  EXPECT_EQ(got.lineage, want.lineage);
  EXPECT_EQ(got.genes, want.genes);
  EXPECT_EQ(got.fitness, want.fitness);
  EXPECT_EQ(got.evaluations, want.evaluations);
}

SWARM_EXPECT_FIELDS(CacheItem, 3);
SWARM_EXPECT_FIELDS(GossipMessage, 6);
inline GossipMessage filled_gossip() {
  GossipMessage m;
  m.kind = GossipKind::kReply;  // not the default, kRequest
  m.sender = 1;
  m.destination = 4;
  m.exchange_id = 0x7'0000'0071;
  m.sent_tick = 0x7'0000'1000;
  // Two items of different sizes, so that genomes landing in the wrong
  // item show.
  m.items.push_back(CacheItem{3, 0x7'0000'0900, Population({filled_genome(1), filled_genome(2)})});
  m.items.push_back(CacheItem{2, 0x7'0000'0800, Population({filled_genome(3)})});
  return m;
}
inline void expect_same(const CacheItem& got, const CacheItem& want) {
  EXPECT_EQ(got.robot_id, want.robot_id);
  EXPECT_EQ(got.timestamp, want.timestamp);
  ASSERT_EQ(got.population.size(), want.population.size());
  for (size_t k = 0; k < want.population.size(); ++k) {
    SCOPED_TRACE("genome " + std::to_string(k));
    expect_same(got.population[k], want.population[k]);
  }
}
inline void expect_same(const GossipMessage& got, const GossipMessage& want) {
  EXPECT_EQ(got.kind, want.kind);
  EXPECT_EQ(got.sender, want.sender);
  EXPECT_EQ(got.destination, want.destination);
  EXPECT_EQ(got.exchange_id, want.exchange_id);
  EXPECT_EQ(got.sent_tick, want.sent_tick);
  ASSERT_EQ(got.items.size(), want.items.size());
  for (size_t i = 0; i < want.items.size(); ++i) {
    SCOPED_TRACE("item " + std::to_string(i));
    expect_same(got.items[i], want.items[i]);
  }
}

SWARM_EXPECT_FIELDS(JoinSample, 3);
inline JoinSample filled_join() {
  JoinSample j;
  j.nonce = 0x8'0000'0081;
  j.robot_id = 3;
  j.ready = true;
  return j;
}
inline void expect_same(const JoinSample& got, const JoinSample& want) {
  EXPECT_EQ(got.nonce, want.nonce);
  EXPECT_EQ(got.robot_id, want.robot_id);
  EXPECT_EQ(got.ready, want.ready);
}

}  // namespace swarm::test
