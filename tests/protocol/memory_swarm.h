#pragma once
// The distributed swarm's processes in one test, each on a thread of its
// own over a MemoryNet (core/memory_link.h), started as the shell tests of
// tests/multiprocess start the programs over DDS: the same process classes
// the world_server, robot_node and monitor programs run, from the same
// experiment Setup. Virtual time: a test of 30 s timeouts runs in
// milliseconds.

#include <gtest/gtest.h>
#include <spdlog/sinks/base_sink.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/memory_link.h"
#include "experiment/experiment.h"
#include "experiment/process_defs.h"
#include "util/file_io.h"

namespace swarm::test {

// One process: its link, its thread, and how it ended.
class Process {
 public:
  static constexpr int kKilled = -9;  // severed: what kill -9 leaves

  // Makes the link here (holding the time until the thread waits) and runs
  // `body` on a thread of its own, which closes the link when done.
  using Body = std::function<int(Process&, MemoryLink&, std::ostream&)>;
  Process(MemoryNet& net, Role role, uint32_t robots, Body body, std::function<void()> done)
      : on_done(std::move(done)), link_(std::make_unique<MemoryLink>(net, role, robots)) {
    thread_ = std::thread([this, body = std::move(body)] {
      try {
        status_ = body(*this, *link_, err_);
      } catch (const LinkSevered&) {
        status_ = kKilled;
      }
      link_->close();
      done_ = true;
      if (on_done) on_done();
    });
  }
  ~Process() { join(); }
  int join() {
    if (thread_.joinable()) thread_.join();
    return status_;
  }
  bool done() const { return done_; }
  MemoryLink& link() { return *link_; }
  // What it said to the person (stderr), once joined.
  std::string err() const { return err_.str(); }
  // Stops it, as SIGTERM would.
  void stop() { stop_ = true; }
  // Runs when its thread is done (the swarm's supervisor hears of it).
  const std::function<void()> on_done;
  const std::atomic<bool>& stop_flag() const { return stop_; }

 private:
  std::unique_ptr<MemoryLink> link_;
  std::ostringstream err_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> done_{false};
  int status_ = -1;
  std::thread thread_;
};

// The processes' log lines while it lives (spdlog's default logger is a
// program's log), kept for the test to read instead of printed. The
// processes log from their threads while the test reads: one mutex for both.
class LogCapture {
 public:
  LogCapture() : sink_(std::make_shared<Sink>()), previous_(spdlog::default_logger()) {
    auto logger = std::make_shared<spdlog::logger>("test", sink_);
    logger->set_level(spdlog::level::info);
    spdlog::set_default_logger(logger);
  }
  ~LogCapture() { spdlog::set_default_logger(previous_); }
  bool has(const std::string& s) { return sink_->has(s); }

 private:
  class Sink : public spdlog::sinks::base_sink<std::mutex> {
   public:
    bool has(const std::string& s) {
      std::lock_guard<std::mutex> l(mutex_);
      return text_.find(s) != std::string::npos;
    }

   protected:
    void sink_it_(const spdlog::details::log_msg& m) override {
      text_.append(m.payload.data(), m.payload.size());
      text_ += '\n';
    }
    void flush_() override {}

   private:
    std::string text_;
  };
  std::shared_ptr<Sink> sink_;
  std::shared_ptr<spdlog::logger> previous_;
};

class MemorySwarm {
 public:
  // `experiment`: an experiment file's text; its run folder is a fresh
  // temporary one.
  explicit MemorySwarm(const std::string& experiment, const std::string& name) {
    dir_ = std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    const std::string path = (dir_ / "exp.txtpb").string();
    std::ofstream(path) << experiment;
    experiment::Overrides o;
    o.out = (dir_ / "run").string();
    const auto errors = experiment::load_setup(path, o, &setup_);
    EXPECT_TRUE(errors.empty()) << experiment::to_string(errors);
  }
  ~MemorySwarm() {
    procs_.clear();
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }

  const experiment::Setup& setup() const { return setup_; }
  // Whether a process logged a line holding `s`.
  bool logged(const std::string& s) { return log_.has(s); }
  uint32_t robots() const { return static_cast<uint32_t>(setup_.world.robot_count); }
  std::string run_dir() const { return setup_.out_dir; }
  MemoryNet& net() { return net_; }

  Process& world(std::function<void(world::WorldProcessDef&)> tweak = {}) {
    auto def = experiment::world_process_def(setup_);
    if (tweak) tweak(def);
    return add(Role::kWorld, [def](Process& p, MemoryLink& link, std::ostream& err) {
      world::World w(def.world);
      util::ProgressLine quiet(true);
      return world::WorldProcess(def, w, link, p.stop_flag(), err).run(quiet);
    });
  }

  // `id`: kAnyId asks for a free one. `killed`: called by the crash plan's
  // kill (the process is severed then).
  Process& robot(uint32_t id, std::function<void(robot::RobotProcessDef&)> tweak = {}) {
    auto def = experiment::robot_process_def(setup_);
    def.id = id;
    if (tweak) tweak(def);
    return add(Role::kRobot, [this, def](Process& p, MemoryLink& link, std::ostream& err) {
      robot::RobotProcessEnv env;
      env.die = [this, &link] { kill(link); };  // in a frame's dispatch: the link's mutex is held
      env.new_nonce = [this] { return ++nonces_ * 0x9e3779b97f4a7c15ull | 1; };
      env.stop = &p.stop_flag();
      env.err = &err;
      return robot::RobotProcess(def, link, std::move(env)).run();
    });
  }

  Process& monitor(std::function<void(monitor::MonitorProcessDef&)> tweak = {}) {
    auto def = experiment::monitor_process_def(setup_);
    if (tweak) tweak(def);
    return add(Role::kMonitor, [this, def](Process& p, MemoryLink& link, std::ostream& err) {
      monitor::MonitorProcess m(def, experiment::summarize(setup_), p.stop_flag(), err);
      if (const int status = m.open([&link] { return link.now_s(); }); status != 0) return status;
      util::ProgressLine quiet(true);
      return m.run(link, quiet);
    });
  }

  // Kills the process of `link` as kill -9 would, and holds the time still
  // until a supervisor (supervise()) has started what it restarts.
  // REQUIRES: the link's mutex held (from a handler).
  void kill(MemoryLink& link) {
    link.sever();
    std::lock_guard<std::mutex> l(mu_);
    holds_.push_back(std::make_unique<MemoryNet::Sleeper>(net_));
    cv_.notify_all();
  }
  // Lets the time go on after kill() without a supervisor.
  void release_holds() {
    std::lock_guard<std::mutex> l(mu_);
    holds_.clear();
  }
  // As launch/swarm_launch.sh does: a robot killed (kKilled) is started
  // again at once with the same id, once; returns when every process has
  // ended. `restart(id)` starts the new one.
  void supervise(const std::function<void(uint32_t id)>& restart, const std::vector<Process*>& robots) {
    std::vector<bool> restarted(robots.size(), false);
    std::unique_lock<std::mutex> l(mu_);
    for (;;) {
      cv_.wait(l, [&] { return !holds_.empty() || all_done(); });
      if (holds_.empty()) return;
      l.unlock();
      for (size_t id = 0; id < robots.size(); ++id) {
        // The killed process's thread unwinds; the time stands still meanwhile.
        if (!restarted[id] && robots[id]->link().severed() && robots[id]->join() == Process::kKilled) {
          restarted[id] = true;
          restart(static_cast<uint32_t>(id));
        }
      }
      l.lock();
      holds_.clear();
    }
  }

  // A run folder's file, whole ("" if missing).
  std::string file(const std::string& name) const {
    std::string text;
    return util::read_file(setup_.out_dir + "/" + name, &text) ? text : "";
  }
  // Waits until every process has ended.
  void join_all() {
    std::unique_lock<std::mutex> l(mu_);
    cv_.wait(l, [&] { return all_done(); });
  }

 private:
  bool all_done() const {
    for (const auto& p : procs_) {
      if (!p->done()) return false;
    }
    return true;
  }
  Process& add(Role role, Process::Body body) {
    std::lock_guard<std::mutex> l(mu_);
    procs_.push_back(std::make_unique<Process>(net_, role, robots(), std::move(body), [this] {
      std::lock_guard<std::mutex> g(mu_);
      cv_.notify_all();
    }));
    return *procs_.back();
  }

  LogCapture log_;
  std::filesystem::path dir_;
  experiment::Setup setup_;
  MemoryNet net_;
  std::atomic<uint64_t> nonces_{0};
  std::mutex mu_;  // procs_, holds_
  std::condition_variable cv_;
  std::vector<std::unique_ptr<MemoryNet::Sleeper>> holds_;  // the time, from a kill to the restart
  std::vector<std::unique_ptr<Process>> procs_;
};

}  // namespace swarm::test
