#pragma once
// What a process of the distributed swarm needs of its transport beyond the
// Bus: the seam between the processes' loops (robot_node/robot_process.h,
// world_server/world_process.h, monitor/monitor_process.h) and the network.
// dds::DdsBus is the real one; the links of a MemoryNet (core/memory_link.h)
// carry the same messages between processes of one test, in virtual time.
//
// Samples come in two ways, as they do over DDS. Frames (at a robot) and
// motors (at the world) are dispatched as they arrive, on the transport's
// own thread (Cyclone's listener), each dispatch under mutex() and waking
// wait_until(): the lockstep's critical path has no hand-off to the
// process's thread. Everything else (reports, statuses, joins, stats) waits
// until the process's own thread calls poll().

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "core/bus.h"
#include "core/messages.h"

namespace swarm {

// Which process a link belongs to: what it writes and reads.
enum class Role { kWorld, kRobot, kMonitor };

class NodeLink : public Bus {
 public:
  static constexpr uint32_t kAnyId = kAnyRobotId;  // a join asking for any free id

  // Safe while the transport's thread may dispatch.
  void add(FrameHandler* h);
  void add(MotorHandler* h);
  void add(ReportHandler* h);
  void add(StatusHandler* h);
  void remove(MotorHandler* h);
  // Every handler leaves the link; none runs after this returns (dispatch
  // holds the mutex). Call it before destroying handlers that a dispatch
  // may still reach: frames keep arriving until the link itself goes.
  void clear_handlers();
  // clear_handlers() on every way out of a scope: declared after the
  // handlers it guards, it is destroyed before them.
  struct HandlersGuard {
    NodeLink& link;
    ~HandlersGuard() { link.clear_handlers(); }
  };
  // A dispatch wakes wait_until() only when this says so (checked with the
  // mutex held); unset, every dispatch wakes it. The world wakes its main
  // thread only at the end: once per motor costs about 25 futex calls a
  // tick at 50 robots.
  void set_wake_when(std::function<bool()> f);

  // World: a robot asks to join (robot_id = kAnyId asks for a free id);
  // `ready`: it is set up and answers frames from now on. In poll().
  std::function<void(uint64_t nonce, uint32_t robot_id, bool ready)> on_join;
  // Robot: the world's answer. In poll().
  std::function<void(uint64_t nonce, uint32_t robot_id, bool ready)> on_join_reply;
  // Monitor: a robot's counters (swarm_robot_stats). In poll().
  std::function<void(const RobotStats&)> on_robot_stats;

  using Bus::publish;
  virtual void publish_join(uint64_t nonce, uint32_t robot_id, bool ready) = 0;        // robot
  virtual void publish_join_reply(uint64_t nonce, uint32_t robot_id, bool ready) = 0;  // world
  virtual void publish(const RobotStats& s) = 0;                                        // robot
  virtual void publish(const LockstepWindow& w) = 0;                                    // world
  virtual void publish(const ArenaView& v) = 0;                                         // world

  // Waits up to `timeout_ns` for samples of the second kind, then
  // dispatches every one that is there. Returns how many.
  virtual int poll(int64_t timeout_ns) = 0;
  // Handlers never run concurrently: dispatch and poll() hold this mutex,
  // and so must the caller whenever it touches handler state.
  std::mutex& mutex() { return mu_; }
  // With the mutex held by `lock`: waits until `done()` or `timeout_ns`
  // (dispatches wake it). Returns done().
  virtual bool wait_until(std::unique_lock<std::mutex>& lock, const std::function<bool()>& done,
                          int64_t timeout_ns) = 0;
  // Waits (bounded) until every reliable sample written is acknowledged.
  virtual void wait_for_acks(int64_t timeout_ns) = 0;
  // Peers of the lockstep matched both ways (world: robots; robot: the
  // world): a Frame written before the world's writer knows a robot's
  // reader never reaches that robot.
  virtual uint32_t lockstep_matched() const = 0;
  // Robot: only this robot's slot of each frame is checked and copied.
  virtual void set_frame_slot(uint32_t robot_id) = 0;
  // The malformed samples dropped, by topic, for a final line:
  // "malformed samples 0" or "malformed samples 3 (2 frame, 1 join)".
  virtual std::string dropped_summary() const = 0;
  // Seconds on the clock the process waits by (steady; virtual in a MemoryNet).
  virtual double now_s() const = 0;

 protected:
  // For the transport, with the mutex held: hand a sample to the handlers.
  void dispatch(const Frame& f) {
    for (auto* h : frames_) h->on_frame(f);
  }
  void dispatch(const MotorCommand& m) {
    for (auto* h : motors_) h->on_motor(m);
  }
  void dispatch(const EvaluationReport& r) {
    for (auto* h : reports_) h->on_report(r);
  }
  void dispatch(const WorldStatus& s) {
    for (auto* h : statuses_) h->on_status(s);
  }
  // After a dispatch of the first kind, with the mutex held: whether it
  // should wake wait_until().
  bool wakes() const { return !wake_when_ || wake_when_(); }

  std::mutex mu_;
  std::condition_variable cv_;

 private:
  std::vector<FrameHandler*> frames_;
  std::vector<MotorHandler*> motors_;
  std::vector<ReportHandler*> reports_;
  std::vector<StatusHandler*> statuses_;
  std::function<bool()> wake_when_;
};

}  // namespace swarm
