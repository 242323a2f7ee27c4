#pragma once
// The bus over Cyclone DDS (docs/design.md, "What runs": over DDS): the "body" domain,
// reliable. The same world, robot and monitor classes publish and handle
// the same plain messages as on InMemoryBus; this class converts at the edge,
// drops samples that decode to nonsense (counted, logged once per reason and
// then every 1000th time), and dispatches frames (robot) and motors (world)
// in Cyclone's listener, everything else in poll(), on the caller's thread.
//
// Samples are believed for who wrote them (issue 33; core/sender_binding.h):
// the world takes robot k's motors only from the process whose join it
// granted k; a robot takes frames and the final status only from the world
// that answered its join; the monitor takes robot k's reports and stats only
// from the process granted k (seen in the joins) and statuses only from the
// first world it hears. Samples from any other process are dropped, counted by
// topic ("from another process" in dropped_summary) and warned about. A
// robot speaks in a partition that names it (core/run_partition.h), and a
// sample for robot k from a writer whose partition names another robot is
// dropped the same way: under DDS Security that binds each robot's samples
// to its certificate.

#include <array>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/node_link.h"
#include "core/sender_binding.h"
#include "dds/dds_config.h"
#include "dds/dds_convert.h"
#include "dds/dds_entities.h"
#include "dds/sender_of.h"

namespace swarm::dds {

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
  // Robot: a frame whose robot ate more plants in one tick is refused (the
  // most the run's arena holds: PlantDef::most()).
  int32_t max_plants = kMaxPlantsEaten;
  // Robot: the id it speaks for, which names the partition of its motors,
  // reports, joins and stats (core/run_partition.h); kAnyRobotId for one
  // that takes a free id.
  uint32_t robot_id = kAnyRobotId;
};

// The lockstep's readers and writers: Frame and Motor (shared with
// bench/distributed/dds_lockstep, which must run exactly the swarm's body).
struct BodyQos {
  Qos frame, motor;
  BodyQos();
};

// Which topic a dropped sample came on.
enum class Drop : int { kFrame = 0, kMotor, kReport, kStatus, kJoin, kRobotStats, kCount };

class DdsBus : public NodeLink {
 public:
  DdsBus(Role role, const BusDef& def);
  ~DdsBus() override;

  void publish(const Frame& f) override;
  void publish(const MotorCommand& m) override;
  void publish(const EvaluationReport& r) override;
  void publish(const WorldStatus& s) override;
  void publish_join(uint64_t nonce, uint32_t robot_id, bool ready) override;
  void publish_join_reply(uint64_t nonce, uint32_t robot_id, bool ready) override;
  void publish(const RobotStats& s) override;
  void publish(const LockstepWindow& w) override;
  void publish(const ArenaView& v) override;

  int poll(int64_t timeout_ns) override;
  bool wait_until(std::unique_lock<std::mutex>& lock, const std::function<bool()>& done,
                  int64_t timeout_ns) override;
  void wait_for_acks(int64_t timeout_ns) override;
  // Wakes a poll() in progress (e.g. from a signal-watching thread).
  void wake() { waitset_->wake(); }

  // The smaller of the readers our lockstep writer matched and the writers
  // our lockstep reader matched (world: frames out, motors in; robot:
  // motors out, frames in). One way is not enough: a Frame written before
  // the world's writer knows a robot's reader never reaches that robot.
  uint32_t lockstep_matched() const override;
  // Readers our report writer, or our status writer, matched (the
  // monitor's, an inspector's).
  uint32_t report_readers() const;
  uint32_t status_readers() const;
  uint32_t join_readers() const;  // the world's, the monitor's

  // Robot: frames are checked and copied for this robot's slot only (the
  // whole frame costs 4 us of a robot's ~110 us tick, for 49 slots it never
  // reads). Unset: every slot.
  void set_frame_slot(uint32_t robot_id) override {
    std::lock_guard<std::mutex> l(mu_);
    frame_slot_ = robot_id;
  }

  uint64_t dropped(Drop d) const { return dropped_[static_cast<int>(d)]; }
  // Dropped: written by another process than the one bound to speak.
  uint64_t foreign(Drop d) const { return foreign_[static_cast<int>(d)]; }
  // World, monitor: the process robot k's samples are believed from ({0,
  // 0}: none yet, or granted anew and its join not yet seen).
  SenderId speaker(uint32_t robot) const { return robots_.bound(robot); }
  uint64_t dropped_total() const;
  std::string dropped_summary() const override;
  double now_s() const override;

 private:
  void drop(Drop d, const std::string& why);
  void drop_foreign(Drop d, const std::string& why);
  using DropCounts = std::array<uint64_t, static_cast<int>(Drop::kCount)>;
  // Counts a drop in `counts`, warning at the first and every 1000th.
  static void count_drop(DropCounts& counts, Drop d, const char* from, const std::string& why);
  // The world's process: whether a sample that `reader` took (with `info`)
  // is from it. A robot believes the world that answered its join (anyone
  // before that), the monitor the first world it hears.
  bool from_world(dds_entity_t reader, const dds_sample_info_t& info, Drop d);
  // Monitor: whether a report or stats sample of `robot` is from the process
  // the world granted that id (at a join the monitor saw), or else the
  // first to speak for it (a monitor started after the joins).
  bool from_robot(dds_entity_t reader, const dds_sample_info_t& info, uint32_t robot, Drop d);
  // World, monitor: whether the writer's partition lets it speak for
  // `robot` (dropped and said if not).
  bool in_partition_of(const Writer& w, uint32_t robot, Drop d, const char* what);
  int take_frames();
  int take_motors();
  static void on_data_available(dds_entity_t reader, void* arg);

  Role role_;
  BusDef def_;
  std::shared_ptr<Entity> domain_;  // declared first: destroyed last
  Entity participant_;
  // Before the endpoints: deleted after them. In the run's partition, and
  // (a robot's writers, the readers of what robots speak) in the speakers'.
  Entity pub_, sub_, speak_pub_, speakers_sub_;
  Entity t_frame_, t_motor_, t_report_, t_status_, t_control_, t_join_, t_join_reply_, t_stats_,
      t_lockstep_, t_view_;
  Entity w_frame_, w_motor_, w_report_, w_status_, w_control_, w_join_, w_join_reply_, w_stats_,
      w_lockstep_, w_view_;
  Entity r_frame_, r_motor_, r_report_, r_status_, r_join_, r_join_reply_, r_stats_;
  std::unique_ptr<WaitSet> waitset_;
  WireFrame wire_frame_;
  WireView wire_view_;
  Frame frame_in_;
  uint32_t frame_slot_ = kAllSlots;
  DropCounts dropped_{};  // malformed
  DropCounts foreign_{};  // from another process
  SenderOf sender_of_;
  SenderBinding robots_;                // world, monitor: robot k's process, bound at its join
  JoinAskers asked_;                    // monitor: who asked with which nonce
  std::vector<uint64_t> bound_nonce_;   // world: the join each robot is bound by
  SenderBinding world_{1};              // robot, monitor: the world's process
  SenderId joining_;                    // world: who sent the join being answered
  uint64_t joining_nonce_ = 0;
  std::atomic<uint64_t> join_nonce_{0};  // robot: our latest join's nonce
};

// One Cyclone domain per id per process: DdsBus and DdsRadio of the same
// swarm in one process share it. Created with the given XML on first use.
std::shared_ptr<Entity> acquire_domain(uint32_t id, const std::string& config_xml);

}  // namespace swarm::dds
