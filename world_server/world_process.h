#pragma once
// The world of the distributed swarm as a process, over any NodeLink
// (core/node_link.h): dds::DdsBus in the world_server program, a MemoryNet's
// link in tests. It answers joins (world_server/join_desk.h), waits for its
// robots (or its start timeout), runs the lockstep to the last tick or a
// stop (LockstepDriver), publishes the final status that ends the run for
// the robots and the monitor, and says its line.

#include <atomic>
#include <cstdint>
#include <iosfwd>

#include "core/node_link.h"
#include "util/progress_line.h"
#include "world_server/join_desk.h"
#include "world_server/world.h"
#include "world_server/lockstep.h"
#include "world_server/world_def.h"
#include "world_server/world_lines.h"
#include "world_server/world_node.h"

namespace swarm::world {

struct WorldProcessDef {
  WorldDef world;
  uint64_t ticks = 0;                  // the run's length
  int64_t deadline_ns = 200'000'000;   // a tick waits this long for motors
  // A frame is sent again after this long without all answers. Much shorter
  // (20 ms), a tick slowed by gossip load draws a second frame and 50
  // duplicate motors, which make the next tick slower still.
  int64_t republish_ns = 100'000'000;
  double start_timeout_s = 120;        // for every robot to be ready
  // The arena for watchers (swarm_view), this many times a second of the
  // clock, whatever the ticks' rate; 0: none.
  double view_hz = 10;
};

// The lockstep to the last tick or a stop. The motor dispatch advances the
// ticks (world_server/lockstep.h); the calling thread keeps time: the
// deadline, republishing, joins, for watchers the lockstep windows
// (swarm_lockstep, about one a second) and the arena (swarm_view, view_hz),
// the progress line.
class LockstepDriver {
 public:
  LockstepDriver(NodeLink& link, WorldNode& node, const WorldProcessDef& def, util::ProgressLine& progress);
  RunStats run(const std::atomic<bool>& stop);

 private:
  NodeLink& link_;
  WorldNode& node_;
  const WorldProcessDef& def_;
  util::ProgressLine& progress_;
};

class WorldProcess {
 public:
  // `world` (made from def.world before the link, as the program does, so
  // that joins find the world ready) is stepped by the lockstep.
  WorldProcess(const WorldProcessDef& def, World& world, NodeLink& link, const std::atomic<bool>& stop,
               std::ostream& err);
  // The whole sequence. The exit status: 0 done, 1 failed (no robot joined
  // in time), 130 stopped by a request before the run's last tick (the
  // final status still goes out: robots and the monitor end too).
  int run(util::ProgressLine& progress);

 private:
  bool stopped() const { return stop_.load(std::memory_order_relaxed); }
  void answer_joins(JoinDesk& desk);
  void wait_for_robots(const WorldNode& node);

  WorldProcessDef def_;
  World& world_;
  NodeLink& link_;
  const std::atomic<bool>& stop_;
  std::ostream& err_;
};

}  // namespace swarm::world
