#pragma once
// The bus over Cyclone DDS (DESIGN.md §1, transport (a)): the "body" domain,
// reliable. The same world, robot and monitor classes publish and handle
// the same plain messages as on InMemoryBus; this class converts at the edge,
// drops samples that decode to nonsense (counted, logged once per reason and
// then every 1000th time), and dispatches frames (robot) and motors (world)
// in Cyclone's listener, everything else in poll(), on the caller's thread.

#include <array>
#include <condition_variable>
#include <mutex>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/bus.h"
#include "dds/dds_config.h"
#include "dds/dds_convert.h"
#include "dds/dds_entities.h"

namespace swarm::dds {

enum class Role { kWorld, kRobot, kMonitor };

// Each robot's report writer keeps its last this many reports for a
// monitor that joins late (one restarted after a crash).
inline constexpr int32_t kReportHistory = 1000;

struct BusDef {
  uint32_t domain = 0;      // the body domain id
  NetworkDef net;
  uint32_t robots = 50;     // robot ids are 0..robots-1
  // Frames (at a robot) and motors (at the world) are handled inside
  // Cyclone's data-available listener, on its receive thread, instead of
  // waking our thread through a waitset: one thread switch less per robot
  // per tick, on the lockstep's critical path.
  bool listeners = true;
  // The participant's USER_DATA (core/identity.h); "" for none.
  std::string identity{};
};

// The lockstep's readers and writers: Frame and Motor (shared with
// bench/distributed/dds_lockstep, which must run exactly the swarm's body).
struct BodyQos {
  Qos frame, motor;
  BodyQos();
};

// Why a received sample was dropped.
enum class Drop : int { kFrame = 0, kMotor, kReport, kStatus, kJoin, kRobotStats, kCount };

class DdsBus : public Bus {
 public:
  static constexpr uint32_t kAnyId = 0xFFFFFFFFu;

  DdsBus(Role role, const BusDef& def);
  ~DdsBus() override;

  // Safe while listeners may fire.
  void add(FrameHandler* h) { std::lock_guard<std::mutex> l(mu_); frames_.push_back(h); }
  void add(MotorHandler* h) { std::lock_guard<std::mutex> l(mu_); motors_.push_back(h); }
  void add(ReportHandler* h) { std::lock_guard<std::mutex> l(mu_); reports_.push_back(h); }
  void add(StatusHandler* h) { std::lock_guard<std::mutex> l(mu_); statuses_.push_back(h); }
  void remove(MotorHandler* h) {
    std::lock_guard<std::mutex> l(mu_);
    std::erase(motors_, h);
  }
  // Every handler leaves the bus; none runs after this returns (dispatch
  // holds the mutex). Call it before destroying handlers that a listener
  // may still reach: frames keep arriving on Cyclone's thread until the
  // bus itself goes.
  void clear_handlers() {
    std::lock_guard<std::mutex> l(mu_);
    frames_.clear();
    motors_.clear();
    reports_.clear();
    statuses_.clear();
  }
  // clear_handlers() on every way out of a scope: declared after the
  // handlers it guards, it is destroyed before them.
  struct HandlersGuard {
    DdsBus& bus;
    ~HandlersGuard() { bus.clear_handlers(); }
  };
  // A listener dispatch wakes wait_until() only when this says so (checked
  // with the mutex held); unset, every dispatch wakes it. The world wakes its
  // main thread only at the end: once per motor costs about 25 futex calls a
  // tick at 50 robots.
  void set_wake_when(std::function<bool()> f) {
    std::lock_guard<std::mutex> l(mu_);
    wake_when_ = std::move(f);
  }
  // Robot: frames are checked and copied for this robot's slot only (the
  // whole frame costs 4 us of a robot's ~110 us tick, for 49 slots it never
  // reads). Unset: every slot.
  void set_frame_slot(uint32_t robot_id) {
    std::lock_guard<std::mutex> l(mu_);
    frame_slot_ = robot_id;
  }
  // World: a robot asks to join (robot_id = kAnyId asks for a free id);
  // `ready`: it is set up and answers frames from now on.
  std::function<void(uint64_t nonce, uint32_t robot_id, bool ready)> on_join;
  // Robot: the world's answer.
  std::function<void(uint64_t nonce, uint32_t robot_id, bool ready)> on_join_reply;
  // Monitor: a robot's counters (swarm_robot_stats), handled in poll().
  std::function<void(const RobotStats&)> on_robot_stats;

  void publish(const Frame& f) override;
  void publish(const MotorCommand& m) override;
  void publish(const EvaluationReport& r) override;
  void publish(const WorldStatus& s) override;
  void publish_join(uint64_t nonce, uint32_t robot_id, bool ready);
  void publish_join_reply(uint64_t nonce, uint32_t robot_id, bool ready);
  void publish(const RobotStats& s);  // robot
  void publish(const LockstepWindow& w);  // world

  // Waits up to `timeout_ns` for samples, then dispatches every one that is
  // available. Returns how many were dispatched.
  int poll(int64_t timeout_ns);

  // Handlers never run concurrently: listener dispatch and poll() hold this
  // mutex, and so must the caller whenever it touches handler state.
  std::mutex& mutex() { return mu_; }
  // With the mutex held by `lock`: waits until `done()` or `timeout_ns`
  // (listener dispatches wake it). Returns done().
  bool wait_until(std::unique_lock<std::mutex>& lock, const std::function<bool()>& done,
                  int64_t timeout_ns);
  // Waits (bounded) until every reliable sample we wrote is acknowledged.
  void wait_for_acks(int64_t timeout_ns);
  // Wakes a poll() in progress (e.g. from a signal-watching thread).
  void wake() { waitset_->wake(); }

  // Peers of the lockstep matched both ways (for waiting on discovery): the
  // smaller of the readers our lockstep writer matched and the writers our
  // lockstep reader matched (world: frames out, motors in; robot: motors
  // out, frames in). One way is not enough: a Frame written before the
  // world's writer knows a robot's reader never reaches that robot.
  uint32_t lockstep_matched() const;
  // Readers our report writer, or our status writer, matched (the
  // monitor's, an inspector's).
  uint32_t report_readers() const;
  uint32_t status_readers() const;

  uint64_t dropped(Drop d) const { return dropped_[static_cast<int>(d)]; }
  uint64_t dropped_total() const;
  // The malformed samples dropped, by topic, for a final line:
  // "malformed samples 0" or "malformed samples 3 (2 frame, 1 join)".
  std::string dropped_summary() const;

 private:
  void drop(Drop d, const std::string& why);
  int take_frames();
  int take_motors();
  static void on_data_available(dds_entity_t reader, void* arg);

  Role role_;
  BusDef def_;
  std::shared_ptr<Entity> domain_;  // declared first: destroyed last
  Entity participant_;
  Entity t_frame_, t_motor_, t_report_, t_status_, t_control_, t_join_, t_join_reply_, t_stats_,
      t_lockstep_;
  Entity w_frame_, w_motor_, w_report_, w_status_, w_control_, w_join_, w_join_reply_, w_stats_,
      w_lockstep_;
  Entity r_frame_, r_motor_, r_report_, r_status_, r_join_, r_join_reply_, r_stats_;
  std::unique_ptr<WaitSet> waitset_;
  std::vector<FrameHandler*> frames_;
  std::vector<MotorHandler*> motors_;
  std::vector<ReportHandler*> reports_;
  std::vector<StatusHandler*> statuses_;
  WireFrame wire_frame_;
  Frame frame_in_;
  uint32_t frame_slot_ = kAllSlots;
  std::array<uint64_t, static_cast<int>(Drop::kCount)> dropped_{};
  std::mutex mu_;
  std::condition_variable cv_;
  std::function<bool()> wake_when_;
};

// One Cyclone domain per id per process: DdsBus and DdsRadio of the same
// swarm in one process share it. Created with the given XML on first use.
std::shared_ptr<Entity> acquire_domain(uint32_t id, const std::string& config_xml);

}  // namespace swarm::dds
