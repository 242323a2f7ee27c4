#pragma once
// The whole swarm in one process (docs/design.md, "What runs": one logic, two transports;
// the in-memory one): the world, every robot and the monitor as bus participants
// on an InMemoryBus, gossip over an InMemoryRadio (behind the fault wrapper
// when the experiment injects faults). Deterministic for a given seed: the
// bus dispatches synchronously and the radio delivers in a fixed order.
// The experiment's crashes (core/crash_plan.h) happen here too: a killed
// robot answers no frame and its radio is down; restarted, it continues
// from its state at its last evaluation end before the crash.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "robot_state.pb.h"
#include "core/bus.h"
#include "core/radio_faults.h"
#include "core/radio_memory.h"
#include "core/crash_plan.h"
#include "experiment/experiment.h"
#include "monitor/monitor_node.h"
#include "robot_node/robot.h"
#include "robot_node/robot_node.h"
#include "world_server/world_view.h"
#include "world_server/world.h"
#include "world_server/world_node.h"

namespace swarm::proto {
class Checkpoint;
}

namespace swarm::launch {

class OneProcessSwarm {
 public:
  // `out` may be null (no files). Throws std::invalid_argument if the setup
  // cannot be built (make_setup has already checked it).
  OneProcessSwarm(const experiment::Setup& setup, monitor::RunOutputs* out);

  // One lockstep tick: Frame(t) to every robot, their Motor(t) back, step.
  void step();
  uint64_t tick() const { return world_.tick(); }
  // Call once when the run has reached its last tick: takes the final sample.
  void finish() { monitor_.finish(world_.tick()); }

  const experiment::Setup& setup() const { return setup_; }
  const world::World& world() const { return world_; }
  const robot::Robot& robot(size_t i) const { return *robots_[i]; }
  size_t robot_count() const { return robots_.size(); }
  const monitor::MonitorNode& monitor() const { return monitor_; }
  const FaultyRadio* faulty_radio() const { return faulty_.get(); }
  const std::vector<CrashEvent>& crashes() const { return crash_plan_; }
  // Whether robot `i` is killed now (crashes()).
  bool down(size_t i) const { return !up_.empty() && !up_[i]; }

  // The arena now, with every robot's mind (for the view file); its shape
  // is the header's.
  ArenaView view() const;

  // A hash of the world and every robot's whole state: equal hashes after
  // the same ticks mean bit-identical runs.
  uint64_t state_hash() const;

  // Everything needed to continue bit-identically.
  void save(proto::Checkpoint* out) const;
  // "" on success. REQUIRES: built from the same setup.
  std::string restore(const proto::Checkpoint& in);

 private:
  // The frame to every robot not killed, their controllers evaluated side
  // by side (robot::ControllerBatch): the same motors as each robot's own
  // on_frame, in less time.
  struct Robots : FrameHandler {
    OneProcessSwarm* swarm = nullptr;
    robot::ControllerBatch batch;
    std::vector<robot::RobotNode*> begun;
    std::vector<const robot::Controller*> controllers;
    std::vector<const Sensors*> sensors;
    std::vector<Motor> motors;
    void on_frame(const Frame& f) override;
  };
  void apply_crashes(uint64_t tick);

  experiment::Setup setup_;
  InMemoryBus bus_;
  InMemoryRadio radio_;
  std::unique_ptr<FaultyRadio> faulty_;
  world::World world_;
  world::WorldNode world_node_;
  std::vector<std::unique_ptr<robot::Robot>> robots_;
  std::vector<std::unique_ptr<robot::RobotNode>> robot_nodes_;
  monitor::MonitorNode monitor_;
  std::vector<CrashEvent> crash_plan_;
  Robots frame_handler_;
  std::vector<char> up_;  // with crashes only: whether each robot is alive
  // Each robot the plan kills: its state at its last evaluation end (or its
  // first state), kept until its last crash.
  std::map<uint32_t, proto::RobotState> snapshots_;
  std::vector<GossipMessage> drained_;
};

}  // namespace swarm::launch
