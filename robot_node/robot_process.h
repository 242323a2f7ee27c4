#pragma once
// One robot of the distributed swarm as a process, from its first join to
// its last line, over any NodeLink (core/node_link.h): dds::DdsBus in the
// robot_node program, a MemoryNet's link in tests. The sequence:
//  1. claim an id (the one asked for, or a free one) with a nonce
//    (robot_node/joiner.h); a robot restarted right after a kill -9, whose
//    checkpoint is there, may be refused while the world still counts the
//    killed process present (until the deadline of the tick it died on
//    marks it absent): it asks again, with a fresh nonce (the world keeps
//    its first answer to a nonce), once the world has moved on a tick, up
//    to 3 times; an id still refused then is held by a live process;
//  2. killed by the experiment's crash plan (core/crash_plan.h) and started
//    again, wait while the plan has it dead (by the ticks of the world's
//    frames, which reach every robot's reader, present or not);
//  3. open the radio (the program's: it waits for the radio's discovery);
//  4. wait for the lockstep endpoints, say ready;
//  5. resume from its checkpoint if there is one, run until the world says
//    the run is over (or its last tick is answered, or it is gone),
//    publishing its stats each second; save its checkpoint, say its line.

#include <atomic>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "core/crash_plan.h"
#include "core/node_link.h"
#include "core/radio.h"
#include "core/radio_faults.h"
#include "robot_node/joiner.h"
#include "robot_node/robot_def.h"

namespace swarm::robot {

struct RobotProcessDef {
  uint32_t id = Joiner::kAnyId;  // kAnyId: ask the world for a free one
  uint32_t robots = 50;
  uint64_t ticks = 0;            // the run's length
  uint64_t seed = 1;
  RobotDef robot;
  bool gossip = true;            // false: no radio (newscast off)
  FaultDef faults;               // the experiment's radio faults, around the radio
  std::vector<CrashEvent> crashes;  // the experiment's crash plan
  std::string out_dir;           // run folder: checkpoints in <out_dir>/robots
  uint64_t checkpoint_every = 1;  // at every K-th evaluation end, and at the end
  double idle_s = 30;            // no world, or no frame, for this long: it is gone
  double join_s = 30;            // no answer to a join within this: no world
  double discovery_s = 90;       // the radio's discovery, at most (0 when restarting)
};

// What the process needs from outside its library.
struct RobotProcessEnv {
  // The radio to gossip over, once it has discovered the swarm (at most
  // `discovery_s`, 0 for a robot restarted into a running swarm). Unset or
  // null: no gossip.
  std::function<std::unique_ptr<CountingRadio>(uint32_t id, double discovery_s)> open_radio;
  // Dies at once, as a kill -9 would (the crash plan's kill). The program's
  // never returns; a test's severs its link and returns, and the process
  // then does nothing more.
  std::function<void()> die;
  // A fresh random nonce for each join (never 0).
  std::function<uint64_t()> new_nonce;
  // The id is known (granted or confirmed): e.g. log into robots/robot-<id>.log.
  std::function<void(uint32_t id)> on_id;
  const std::atomic<bool>* stop = nullptr;  // a stop request (SIGINT/SIGTERM)
  std::ostream* err = nullptr;              // what the person reads (stderr)
};

class RobotProcess {
 public:
  RobotProcess(const RobotProcessDef& def, NodeLink& link, RobotProcessEnv env);
  // The whole sequence. The exit status: 0 done (the world said so, or its
  // last tick answered), 1 failed (no free id, or the world gone), 2 bad
  // input (an id held by another running robot), 130 stopped first.
  int run();

 private:
  enum class Rejoin { kNow, kNever, kWorldGone, kStopped };
  bool stopped() const { return env_.stop->load(std::memory_order_relaxed); }
  bool join(Joiner& joiner, bool ready);
  bool await_next_tick();
  Rejoin await_restart(uint32_t id);
  void wait_lockstep_matched();
  int refused(const Joiner& joiner);

  RobotProcessDef def_;
  NodeLink& link_;
  RobotProcessEnv env_;
};

}  // namespace swarm::robot
