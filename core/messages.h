#pragma once
// The messages of docs/design.md, "What runs" as plain structs, shared by the world, the
// robots and the monitor; the bus carries them, the DDS edge converts them.
// A field added here must reach every codec of its message: dds/dds_convert.h
// lists them, and the round-trip tests fail for each one that forgets it.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/arena_view.h"
#include "core/body_types.h"
#include "core/fault_counters.h"
#include "core/link_stats.h"

namespace swarm {

// Frame(t): every robot's sensors after t world steps, and what each ate in
// the step that led here. One sample for the whole swarm (docs/design.md, "The lockstep").
struct Frame {
  uint64_t tick = 0;
  int season = 1;
  std::vector<Sensors> sensors;
  std::vector<int> plants_eaten;
};

// A robot joining the distributed swarm asks for this id to be given a
// free one (robot_node/joiner.h, world_server/join_desk.h).
inline constexpr uint32_t kAnyRobotId = 0xFFFFFFFFu;

// Motor(t): one robot's answer to Frame(t).
struct MotorCommand {
  uint32_t robot_id = 0;
  uint64_t tick = 0;
  Motor motor;
  // The robot published an evaluation report for this tick before this
  // command; the world counts them so the monitor knows how many to expect.
  bool reported = false;
};

// Sent by a robot when one of its evaluations ends (paper §3.3).
struct EvaluationReport {
  uint32_t robot_id = 0;
  uint64_t tick = 0;           // world tick at which the evaluation ended
  uint32_t tau = 0;            // its evaluation time, ticks
  double fitness = 0.0;        // 100 * plants / tau
  uint32_t plants = 0;
  bool is_child = false;       // false: a re-evaluation of a local genome
  uint64_t genome_id = 0;
  uint64_t parent_a = 0;
  uint64_t parent_b = 0;
  double genome_fitness = 0.0;     // the genome's fitness after this update
  uint32_t genome_evaluations = 0;
  // Newscast health at that moment.
  uint32_t cache_fill = 0;
  uint64_t gossip_sent = 0;
  uint64_t gossip_received = 0;
  uint64_t gossip_rejected = 0;
  // The overlay as this robot sees it: the robots whose items its cache
  // holds (the monitor draws the who-knows-whom graph from these), and the
  // mean age of those items in ticks.
  std::vector<uint32_t> cache_peers;
  double cache_age_mean = 0.0;
  friend bool operator==(const EvaluationReport&, const EvaluationReport&) = default;
};

// Published by the world after each step: the swarm's state as a whole.
// tick = t means tick t is done: Frame(t) was answered (so every report of
// tick t has been published) and the step with Motor(t) has been applied.
struct WorldStatus {
  uint64_t tick = 0;
  int season = 1;
  uint32_t robots = 0;
  uint32_t robots_present = 0;
  uint64_t plants_eaten_total = 0;
  uint64_t collisions_total = 0;
  // Evaluation reports published by robots for ticks <= tick (from the
  // `reported` flags of their motor commands): the monitor takes tick as
  // complete once it holds at least this many.
  uint64_t reports_total = 0;
  bool finished = false;  // the run is over
  // This tick's lockstep: frame out to the last motor in (or to the
  // deadline that ended it), that motor's robot (kNoRobot: the deadline's),
  // and the deadlines missed so far. Zero in one process (nothing waits).
  static constexpr uint32_t kNoRobot = 0xFFFFFFFFu;
  uint64_t tick_latency_us = 0;
  uint32_t slowest_robot = kNoRobot;
  uint64_t deadlines_missed = 0;
};

// The lockstep over a window of ticks (about a second), as the world
// publishes it on swarm_lockstep: core/tick_watch.h builds and reads it.
struct LockstepWindow {
  static constexpr int kBuckets = 24;  // bucket k: waits in [2^k, 2^(k+1)) us; 0 also holds 0
  uint64_t tick = 0;                   // the last tick in it
  uint64_t ticks = 0;
  uint64_t sum_us = 0, max_us = 0;
  std::vector<uint64_t> histogram = std::vector<uint64_t>(kBuckets, 0);
  std::vector<std::pair<uint32_t, uint64_t>> last;  // (robot, ticks its motor came last)
  uint64_t deadlines_missed = 0;
  uint32_t robots = 0, present_min = 0, present_max = 0, present_last = 0;
};

// A robot's own counters since it started, published about once a second:
// what the monitor's live line and swarm_inspect read.
struct RobotStats {
  uint32_t robot_id = 0;
  uint64_t tick = 0;          // the last frame answered
  uint64_t evaluations = 0;   // reports published
  MindInView mind;            // the evaluation under way, its genome, its lineage
  uint32_t cache_fill = 0;
  uint64_t radio_dropped = 0; // a radio queue was full, or a sample undecodable
  std::vector<LinkCount> links;
  std::vector<std::pair<std::string, uint64_t>> rejected;  // newscast, by reason, non-zero
  FaultCounters faults;  // its FaultyRadio's, when the experiment injects radio faults
};

}  // namespace swarm
