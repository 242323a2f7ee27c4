#pragma once
// The distributed swarm's transport in one process, for tests: a MemoryNet
// joins the NodeLinks (core/node_link.h) of a world, robots and monitors,
// each process running on a thread of its own, as dds::DdsBus joins
// processes over Cyclone. What it keeps of DDS:
//  - who reads what: frames go to every robot and motors to the world, each
//    dispatched as it arrives on the net's own delivery thread (Cyclone's
//    listener), under the receiving link's mutex; reports, statuses, joins
//    and stats wait in the receiver's inbox for its poll(); the final status
//    goes to the robots too (swarm_control);
//  - nothing is lost, every sample takes the net's latency (50 us by
//    default), in the order sent, and a sample reaches only links that
//    exist when it is sent (volatile), but for reports: a monitor that joins
//    late is sent the last 1000 reports of every robot alive
//    (transient-local);
//  - lockstep_matched(): the world counts the robots' links, a robot the
//    world's; a link that closes or is severed is unmatched at once.
// Time is virtual: it stands still while any process's thread runs, and
// when every thread waits (in poll, wait_until or sleep_for) it jumps to
// the next event: a sample's arrival or the earliest deadline. So what
// happens, and when, does not depend on the machine's speed or load: a
// tick of the lockstep takes two latencies, a 30 s timeout no real time,
// and the tests of the processes' protocols (tests/protocol/) run in
// milliseconds to seconds.
//
// Each link belongs to one thread, which must close it when it is done
// with it: an open link whose thread does not wait holds the time still.
// Make every link before the threads that use them start waiting (the
// thread that makes it holds the time until it waits).

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <thread>
#include <variant>
#include <vector>

#include "core/node_link.h"

namespace swarm {

class MemoryLink;

// Thrown from poll() and wait_until() of a link that was severed (a test's
// kill -9): not a std::exception, so that no process code catches it; the
// process's thread unwinds, and the test catches it.
struct LinkSevered {};

class MemoryNet {
 public:
  explicit MemoryNet(int64_t latency_ns = 50'000);
  ~MemoryNet();  // REQUIRES: every link closed
  MemoryNet(const MemoryNet&) = delete;
  MemoryNet& operator=(const MemoryNet&) = delete;

  double now_s() const;

  // A thread of the test that waits in the net's time (to start a process
  // later than the others, say). Holds the time still from its making to
  // its end, but while it sleeps.
  class Sleeper {
   public:
    explicit Sleeper(MemoryNet& net);
    ~Sleeper();
    void sleep_for(double seconds);

   private:
    friend class MemoryNet;
    MemoryNet& net_;
    std::mutex mu_;
    std::condition_variable cv_;
    size_t actor_;
  };

 private:
  friend class MemoryLink;
  struct Join {
    uint64_t nonce;
    uint32_t id;
    bool ready;
  };
  struct JoinReply {
    uint64_t nonce;
    uint32_t id;
    bool ready;
  };
  using Sample = std::variant<Frame, MotorCommand, EvaluationReport, WorldStatus, Join, JoinReply, RobotStats>;
  struct Delivery {
    MemoryLink* to;
    int64_t due_ns;  // when it arrives
    Sample sample;
  };
  // A thread that may wait: a link's or a Sleeper's.
  struct Actor {
    enum class State { kRunning, kPolling, kWaiting, kSleeping, kGone };
    State state = State::kRunning;
    int64_t deadline_ns = 0;
    std::mutex* mu = nullptr;  // what it waits with
    std::condition_variable* cv[2] = {nullptr, nullptr};
  };

  size_t add_actor(std::mutex* mu, std::condition_variable* a, std::condition_variable* b);
  // With `lock` (the actor's mutex) held: waits in state `s` until `done()`,
  // the deadline, or a wake. Returns done().
  template <class Done>
  bool block(size_t actor, Actor::State s, std::unique_lock<std::mutex>& lock, std::condition_variable& cv,
             int64_t timeout_ns, Done done);
  void remove_actor(size_t actor);
  // With mu_ held.
  void send(MemoryLink* from, Role to, const Sample& s);
  void schedule();  // the delivery thread
  void deliver(Delivery& d);
  // With mu_ held: when every actor waits, moves the time on to the next
  // event (a delivery or a deadline) and returns the actors it wakes.
  std::vector<Actor*> advance();

  const int64_t latency_ns_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  int64_t now_ns_ = 0;
  std::deque<Delivery> queue_;  // in the order sent, so by arrival
  std::vector<MemoryLink*> links_;
  std::deque<Actor> actors_;  // stable addresses; by index
  MemoryLink* delivering_ = nullptr;  // the link a delivery is under way to
  bool waking_ = false;               // advance()'s actors are being woken
  bool stopping_ = false;
  std::thread thread_;
};

class MemoryLink : public NodeLink {
 public:
  // `robots`: the swarm's size (robot ids 0..robots-1).
  MemoryLink(MemoryNet& net, Role role, uint32_t robots);
  ~MemoryLink() override;

  // The process is done: it leaves the net (its readers and writers go).
  void close();
  // Kills the process as kill -9 would: from now on nothing goes out or
  // comes in, the others see it gone, and its thread's next poll() or
  // wait_until() throws LinkSevered. REQUIRES: the link's mutex held, as in
  // a handler (the crash plan's kill happens in a frame's dispatch).
  void sever();
  bool severed() const;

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
  bool wait_until(std::unique_lock<std::mutex>& lock, const std::function<bool()>& done, int64_t timeout_ns) override;
  void wait_for_acks(int64_t) override {}  // nothing is lost on the way
  uint32_t lockstep_matched() const override;
  void set_frame_slot(uint32_t) override {}  // frames arrive whole
  std::string dropped_summary() const override { return "malformed samples 0"; }
  double now_s() const override { return net_.now_s(); }

 private:
  friend class MemoryNet;
  static constexpr size_t kReportHistory = 1000;  // as the DDS report writer's

  MemoryNet& net_;
  const Role role_;
  const uint32_t robots_;
  size_t actor_;
  std::condition_variable poll_cv_;
  // Guarded by the net's mutex.
  bool open_ = true, severed_ = false;
  std::deque<EvaluationReport> history_;  // a robot's last reports, for late monitors
  // Guarded by mu_ (NodeLink's).
  std::deque<MemoryNet::Sample> inbox_;
};

}  // namespace swarm
