#include "dds/dds_bus.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <mutex>

#include "core/run_partition.h"
#include "util/wall_clock.h"

namespace swarm::dds {
namespace {

const char* drop_name(Drop d) {
  switch (d) {
    case Drop::kFrame: return "frame";
    case Drop::kMotor: return "motor";
    case Drop::kReport: return "evaluation report";
    case Drop::kStatus: return "world status";
    case Drop::kJoin: return "join";
    case Drop::kRobotStats: return "robot stats";
    case Drop::kCount: break;
  }
  return "?";
}

// "2 frame, 1 join": the non-zero counts, by topic.
std::string by_topic(const std::array<uint64_t, static_cast<int>(Drop::kCount)>& counts) {
  std::string by;
  for (int d = 0; d < static_cast<int>(Drop::kCount); ++d) {
    if (counts[d] == 0) continue;
    by += (by.empty() ? "" : ", ") + std::to_string(counts[d]) + " " + drop_name(static_cast<Drop>(d));
  }
  return by;
}

}  // namespace

std::shared_ptr<Entity> acquire_domain(uint32_t id, const std::string& config_xml) {
  static std::mutex mu;
  static std::map<uint32_t, std::weak_ptr<Entity>> domains;
  std::lock_guard<std::mutex> lock(mu);
  if (auto d = domains[id].lock()) return d;
  auto d = std::make_shared<Entity>(create_domain(id, config_xml));
  domains[id] = d;
  return d;
}

BodyQos::BodyQos() {
  // Frame: the latest matters, one sample per tick for the whole swarm.
  frame.reliable().keep_last(2);
  // Motor: keyed per robot; the world takes them as they come.
  motor.reliable().keep_last(4);
}

DdsBus::DdsBus(Role role, const BusDef& def)
    : role_(role), def_(def), robots_(def.robots), bound_nonce_(def.robots, 0) {
  domain_ = acquire_domain(def.domain, domain_config(def.domain, def.net));
  Qos pq;
  if (!def.identity.empty()) pq.user_data(def.identity);
  for (const auto& [name, value] : security_properties(def.net.security)) pq.property(name, value);
  participant_ = create_participant(def.domain, &pq);
  waitset_ = std::make_unique<WaitSet>(participant_);
  // A run's endpoints are in its partition (core/run_partition.h), so two
  // swarms on one domain never match: every reader and writer hangs from a
  // subscriber and a publisher made for it (without a run, the default).
  Qos gq;
  if (!def.net.run.empty()) gq.partitions(body_partitions(def.net.run));
  pub_ = create_publisher(participant_, &gq);
  sub_ = create_subscriber(participant_, &gq);
  if (role == Role::kRobot) {
    Qos sq;
    sq.partition(speaker_partition(def.net.run, def.robot_id));
    speak_pub_ = create_publisher(participant_, &sq);
  } else {
    Qos sq;
    sq.partitions(speakers_partitions(def.net.run));
    speakers_sub_ = create_subscriber(participant_, &sq);
  }

  Qos topic_qos;
  topic_qos.reliable().volatile_durability();
  t_frame_ = create_topic(participant_, &swarm_dds_Frame_desc, "swarm_frame", &topic_qos);
  t_motor_ = create_topic(participant_, &swarm_dds_Motor_desc, "swarm_motor", &topic_qos);
  t_report_ = create_topic(participant_, &swarm_dds_EvaluationReport_desc, "swarm_report", &topic_qos);
  t_status_ = create_topic(participant_, &swarm_dds_WorldStatus_desc, "swarm_status", &topic_qos);
  // The status that ends the run goes to the robots on a topic of its own:
  // robots reading every tick's status woke 50 processes once more per tick.
  t_control_ = create_topic(participant_, &swarm_dds_WorldStatus_desc, "swarm_control", &topic_qos);
  t_join_ = create_topic(participant_, &swarm_dds_Join_desc, "swarm_join", &topic_qos);
  t_join_reply_ = create_topic(participant_, &swarm_dds_JoinReply_desc, "swarm_join_reply", &topic_qos);
  t_stats_ = create_topic(participant_, &swarm_dds_RobotStats_desc, "swarm_robot_stats", &topic_qos);
  t_lockstep_ = create_topic(participant_, &swarm_dds_LockstepWindow_desc, "swarm_lockstep", &topic_qos);
  // The arena for watchers: the latest only, lost samples are no loss.
  Qos view_topic_qos;
  view_topic_qos.best_effort();
  t_view_ = create_topic(participant_, &swarm_dds_ArenaView_desc, "swarm_view", &view_topic_qos);

  const BodyQos body;
  const Qos& frame_qos = body.frame;
  const Qos& motor_qos = body.motor;
  // Reports: none may be lost (the monitor's files are the experiment).
  // Transient-local, the last kReportHistory per robot: a monitor started
  // again after a crash is sent what it missed (monitor/monitor_checkpoint.h).
  Qos report_qos;
  report_qos.reliable(DDS_SECS(1)).transient_local().keep_last(kReportHistory);
  Qos status_qos;
  status_qos.reliable().keep_last(64);
  Qos join_qos;
  join_qos.reliable().keep_last(1);

  auto attach = [this](const Entity& r) { waitset_->attach_reader(r); };
  // A reader whose samples are handled in Cyclone's listener.
  auto listened = [&](const Entity& sub, const Entity& topic, const Qos& qos) {
    dds_listener_t* l = dds_create_listener(this);
    dds_lset_data_available(l, &DdsBus::on_data_available);
    const dds_entity_t r = dds_create_reader(sub.get(), topic.get(), qos.get(), l);
    dds_delete_listener(l);
    check(r, "dds_create_reader(listener)");
    return Entity(r);
  };
  switch (role) {
    case Role::kWorld:
      w_frame_ = create_writer(pub_, t_frame_, frame_qos);
      w_status_ = create_writer(pub_, t_status_, status_qos);
      w_control_ = create_writer(pub_, t_control_, join_qos);
      w_join_reply_ = create_writer(pub_, t_join_reply_, join_qos);
      // For watchers (swarm_inspect ticks); nobody in the swarm reads it.
      w_lockstep_ = create_writer(pub_, t_lockstep_, join_qos);
      {
        Qos view_qos;
        view_qos.best_effort().keep_last(1);
        w_view_ = create_writer(pub_, t_view_, view_qos);
      }
      if (def.listeners) {
        r_motor_ = listened(speakers_sub_, t_motor_, motor_qos);
      } else {
        r_motor_ = create_reader(speakers_sub_, t_motor_, motor_qos);
        attach(r_motor_);
      }
      r_join_ = create_reader(speakers_sub_, t_join_, join_qos);
      attach(r_join_);
      {
        // Answers to joins from any other process: a second world in this
        // run, which the robots may join instead (said and counted).
        Qos others;
        others.reliable().keep_last(1).ignore_local();
        r_join_reply_ = create_reader(sub_, t_join_reply_, others);
        attach(r_join_reply_);
      }
      break;
    case Role::kRobot:
      w_motor_ = create_writer(speak_pub_, t_motor_, motor_qos);
      w_report_ = create_writer(speak_pub_, t_report_, report_qos);
      w_join_ = create_writer(speak_pub_, t_join_, join_qos);
      if (def.listeners) {
        r_frame_ = listened(sub_, t_frame_, frame_qos);
      } else {
        r_frame_ = create_reader(sub_, t_frame_, frame_qos);
        attach(r_frame_);
      }
      r_status_ = create_reader(sub_, t_control_, join_qos);
      r_join_reply_ = create_reader(sub_, t_join_reply_, join_qos);
      // Keyed by robot, the latest counts: cumulative, so none is missed.
      w_stats_ = create_writer(speak_pub_, t_stats_, join_qos);
      attach(r_status_);
      attach(r_join_reply_);
      break;
    case Role::kMonitor:
      // Joins and the world's answers: which process is robot k.
      r_join_ = create_reader(speakers_sub_, t_join_, join_qos);
      r_join_reply_ = create_reader(sub_, t_join_reply_, join_qos);
      attach(r_join_);
      attach(r_join_reply_);
      r_report_ = create_reader(speakers_sub_, t_report_, report_qos);
      r_status_ = create_reader(sub_, t_status_, status_qos);
      r_stats_ = create_reader(speakers_sub_, t_stats_, join_qos);
      attach(r_report_);
      attach(r_status_);
      attach(r_stats_);
      break;
  }
}

DdsBus::~DdsBus() {
  // Listeners must not fire into a half-destroyed bus: the readers go first.
  r_frame_.reset();
  r_motor_.reset();
}

void DdsBus::on_data_available(dds_entity_t reader, void* arg) {
  auto* self = static_cast<DdsBus*>(arg);
  bool wake = true;
  try {
    std::lock_guard<std::mutex> lock(self->mu_);
    if (reader == self->r_frame_.get()) self->take_frames();
    if (reader == self->r_motor_.get()) self->take_motors();
    wake = self->wakes();
  } catch (const std::exception& e) {
    spdlog::error("listener: {}", e.what());
  }
  if (wake) self->cv_.notify_all();
}

bool DdsBus::wait_until(std::unique_lock<std::mutex>& lock, const std::function<bool()>& done,
                        int64_t timeout_ns) {
  return cv_.wait_for(lock, std::chrono::nanoseconds(timeout_ns), done);
}

double DdsBus::now_s() const { return util::steady_s(); }

bool DdsBus::from_world(dds_entity_t reader, const dds_sample_info_t& info, Drop d) {
  const SenderId s = sender_of_(reader, info.publication_handle);
  if (world_.check(0, s, role_ == Role::kMonitor) != SenderBinding::Verdict::kOther) return true;
  drop_foreign(d, std::string(role_ == Role::kRobot ? "not from the world this robot joined"
                                                    : "not from the world first heard"));
  return false;
}

int DdsBus::take_frames() {
  return take_all<swarm_dds_Frame>(r_frame_, [&](const swarm_dds_Frame& w, const dds_sample_info_t& info) {
    if (!from_world(r_frame_.get(), info, Drop::kFrame)) return;
    if (auto why = from_wire(w, def_.robots, &frame_in_, frame_slot_, def_.max_plants); !why.empty()) {
      return drop(Drop::kFrame, why);
    }
    dispatch(frame_in_);
  });
}

int DdsBus::take_motors() {
  return take_all<swarm_dds_Motor>(r_motor_, [&](const swarm_dds_Motor& w, const dds_sample_info_t& info) {
    MotorCommand m;
    if (auto why = from_wire(w, &m); !why.empty()) return drop(Drop::kMotor, why);
    const Writer from = sender_of_.writer(r_motor_.get(), info.publication_handle);
    if (!in_partition_of(from, m.robot_id, Drop::kMotor, "motor")) return;
    switch (robots_.check(m.robot_id, from.process, false)) {
      case SenderBinding::Verdict::kSame:
      case SenderBinding::Verdict::kFirst: break;
      case SenderBinding::Verdict::kUnbound:
        return drop_foreign(Drop::kMotor, "for robot " + std::to_string(m.robot_id) + ", which has not joined");
      case SenderBinding::Verdict::kOther:
        return drop_foreign(Drop::kMotor, "for robot " + std::to_string(m.robot_id) +
                                              " from another process than the one that joined as it");
    }
    dispatch(m);
  });
}

void DdsBus::drop(Drop d, const std::string& why) { count_drop(dropped_, d, "", why); }

void DdsBus::drop_foreign(Drop d, const std::string& why) { count_drop(foreign_, d, " from another process", why); }

void DdsBus::count_drop(DropCounts& counts, Drop d, const char* from, const std::string& why) {
  const uint64_t n = ++counts[static_cast<int>(d)];
  if (n == 1 || n % 1000 == 0) spdlog::warn("dropped {} sample #{}{}: {}", drop_name(d), n, from, why);
}

uint64_t DdsBus::dropped_total() const {
  uint64_t n = 0;
  for (uint64_t d : dropped_) n += d;
  return n;
}

std::string DdsBus::dropped_summary() const {
  const std::string by = by_topic(dropped_);
  std::string line = "malformed samples " + std::to_string(dropped_total()) + (by.empty() ? "" : " (" + by + ")");
  uint64_t foreign = 0;
  for (uint64_t d : foreign_) foreign += d;
  if (foreign > 0) line += ", from another process " + std::to_string(foreign) + " (" + by_topic(foreign_) + ")";
  return line;
}

int DdsBus::poll(int64_t timeout_ns) {
  waitset_->wait(timeout_ns);
  std::lock_guard<std::mutex> lock(mu_);
  int n = 0;
  // Joins first: a grant binds the robot's process before its first report.
  if (r_join_) {
    n += take_all<swarm_dds_Join>(r_join_, [&](const swarm_dds_Join& w, const dds_sample_info_t& info) {
      JoinSample j;
      if (auto why = from_wire(w, def_.robots, &j); !why.empty()) return drop(Drop::kJoin, why);
      const Writer writer = sender_of_.writer(r_join_.get(), info.publication_handle);
      const SenderId from = writer.process;
      if (role_ == Role::kWorld && writer.robot != kNamesNoRobot && writer.robot != j.robot_id) {
        // Robot k's certificate may ask for robot k only (a free id is
        // asked from the free ids' partition).
        return void(in_partition_of(writer, j.robot_id, Drop::kJoin, "join"));
      }
      if (role_ == Role::kMonitor) {
        // A grant that came before this join binds its robot now.
        if (const uint32_t k = asked_.note(j.nonce, from); k != JoinAskers::kNoRobot) robots_.bind(k, from);
        return;
      }
      joining_ = from;
      joining_nonce_ = j.nonce;
      if (on_join) on_join(j.nonce, j.robot_id, j.ready);
      joining_nonce_ = 0;
    });
  }
  if (r_join_reply_) {
    n += take_all<swarm_dds_JoinReply>(
        r_join_reply_, [&](const swarm_dds_JoinReply& w, const dds_sample_info_t& info) {
          JoinSample j;
          if (auto why = from_wire(w, &j); !why.empty()) return drop(Drop::kJoin, why);
          if (role_ == Role::kWorld) {
            return drop_foreign(Drop::kJoin, "a second world on domain " + std::to_string(def_.domain) +
                                                 (def_.net.run.empty() ? "" : " in run " + def_.net.run) +
                                                 " answers this swarm's joins: give each swarm a --run (or a --domain) "
                                                 "of its own");
          }
          if (role_ == Role::kMonitor) {
            // The world granted robot k to the process that asked with
            // this nonce: its reports and stats are robot k's from now on.
            // If that join has not come yet, robot k is some new process:
            // unbound until the join comes (the first to speak for it is
            // trusted meanwhile, as by a monitor started after the joins).
            if (!from_world(r_join_reply_.get(), info, Drop::kJoin)) return;
            if (j.robot_id < def_.robots) robots_.bind(j.robot_id, asked_.grant(j.nonce, j.robot_id));
            return;
          }
          // The world is the process that answers our join (again at each
          // new join: a restarted world is another process).
          if (j.nonce == join_nonce_ && j.nonce != 0) {
            world_.bind(0, sender_of_(r_join_reply_.get(), info.publication_handle));
          }
          if (on_join_reply) on_join_reply(j.nonce, j.robot_id, j.ready);
        });
  }
  if (r_frame_ && !def_.listeners) n += take_frames();
  if (r_motor_ && !def_.listeners) n += take_motors();
  if (r_report_) {
    n += take_all<swarm_dds_EvaluationReport>(
        r_report_, [&](const swarm_dds_EvaluationReport& w, const dds_sample_info_t& info) {
          EvaluationReport r;
          if (auto why = from_wire(w, def_.robots, &r); !why.empty()) return drop(Drop::kReport, why);
          if (!from_robot(r_report_.get(), info, r.robot_id, Drop::kReport)) return;
          dispatch(r);
        });
  }
  if (r_status_) {
    n += take_all<swarm_dds_WorldStatus>(
        r_status_, [&](const swarm_dds_WorldStatus& w, const dds_sample_info_t& info) {
          if (!from_world(r_status_.get(), info, Drop::kStatus)) return;
          WorldStatus s;
          if (auto why = from_wire(w, &s); !why.empty()) return drop(Drop::kStatus, why);
          dispatch(s);
        });
  }
  if (r_stats_) {
    n += take_all<swarm_dds_RobotStats>(
        r_stats_, [&](const swarm_dds_RobotStats& w, const dds_sample_info_t& info) {
          RobotStats r;
          if (auto why = from_wire(w, def_.robots, &r); !why.empty()) {
            return drop(Drop::kRobotStats, why);
          }
          if (!from_robot(r_stats_.get(), info, r.robot_id, Drop::kRobotStats)) return;
          if (on_robot_stats) on_robot_stats(r);
        });
  }
  return n;
}

bool DdsBus::in_partition_of(const Writer& w, uint32_t robot, Drop d, const char* what) {
  if (may_speak_for(w.robot, robot)) return true;
  const std::string id = robot == kAnyRobotId ? std::string("any free id") : "robot " + std::to_string(robot);
  drop_foreign(d, std::string("a ") + what + " for " + id + " from a writer in " +
                      (w.robot == kNamesUnclear ? std::string("a partition of no one robot")
                                                : "robot " + std::to_string(w.robot) + "'s partition"));
  return false;
}

bool DdsBus::from_robot(dds_entity_t reader, const dds_sample_info_t& info, uint32_t robot, Drop d) {
  const Writer w = sender_of_.writer(reader, info.publication_handle);
  if (!in_partition_of(w, robot, d, d == Drop::kReport ? "report" : "robot stats sample")) return false;
  const SenderId s = w.process;
  if (robots_.check(robot, s, true) != SenderBinding::Verdict::kOther) return true;
  drop_foreign(d, "robot " + std::to_string(robot) + "'s, from another process than the one that joined as it");
  return false;
}

}  // namespace swarm::dds
