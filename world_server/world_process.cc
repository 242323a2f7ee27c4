#include "world_server/world_process.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <ostream>
#include <string>

#include "core/tick_watch.h"
#include "world_server/world_view.h"
#include "util/text.h"

namespace swarm::world {
namespace {

constexpr int64_t kMs = 1'000'000;  // nanoseconds

}  // namespace

LockstepDriver::LockstepDriver(NodeLink& link, WorldNode& node, const WorldProcessDef& def,
                               util::ProgressLine& progress)
    : link_(link), node_(node), def_(def), progress_(progress) {}

RunStats LockstepDriver::run(const std::atomic<bool>& stop) {
  const auto stopped = [&stop] { return stop.load(std::memory_order_relaxed); };
  const auto robots = static_cast<uint32_t>(node_.world().def().robot_count);
  Lockstep::Def ldef;
  ldef.ticks = def_.ticks;
  ldef.deadline_ns = def_.deadline_ns;
  ldef.republish_ns = def_.republish_ns;
  Lockstep step(&node_, &link_, ldef, [this] { return static_cast<int64_t>(link_.now_s() * 1e9); });
  step.on_presence = [&](uint32_t present, uint64_t tick) {
    spdlog::info("robots present {}/{} at tick {}", present, robots, tick);
  };
  link_.add(static_cast<MotorHandler*>(&step));
  link_.set_wake_when([&] { return step.finished(); });
  // The lockstep summed over about a second, for watchers (swarm_lockstep):
  // one sample a second for them instead of a status a tick.
  TickWatch window;
  node_.after_status = [&window](const WorldStatus& s) { window.on_status(s); };
  double window_at = link_.now_s();
  // The arena's view, each with its shape (a few hundred bytes): a watcher
  // that comes late needs nothing else.
  const double view_period = def_.view_hz > 0 ? 1.0 / def_.view_hz : 0;
  double view_at = link_.now_s() - view_period;
  const int64_t max_wait = view_period > 0 ? std::min<int64_t>(100 * kMs, static_cast<int64_t>(view_period * 1e9))
                                           : 100 * kMs;
  const double t0 = link_.now_s();
  std::unique_lock<std::mutex> lock(link_.mutex());
  step.start();
  while (!stopped() && !step.finished()) {
    const int64_t wait = step.on_timer();
    if (step.finished()) break;
    if (link_.now_s() - window_at >= 1.0) {
      window_at = link_.now_s();
      if (window.ticks() > 0) link_.publish(window.window());
      window.reset();
    }
    if (view_period > 0 && link_.now_s() - view_at >= view_period) {
      view_at = link_.now_s();
      link_.publish(arena_view(node_.world(), true));
    }
    if (progress_.due()) {
      progress_.show(progress_line(node_.world().tick(), def_.ticks, link_.now_s() - t0, node_.present_count(), robots));
    }
    lock.unlock();
    link_.poll(0);  // joins
    lock.lock();
    if (wait > 0) {
      link_.wait_until(lock, [&] { return step.finished() || stopped(); }, std::min<int64_t>(wait, max_wait));
    }
  }
  if (window.ticks() > 0) link_.publish(window.window());
  node_.after_status = nullptr;
  lock.unlock();
  link_.set_wake_when(nullptr);
  link_.remove(static_cast<MotorHandler*>(&step));
  return {link_.now_s() - t0, step.republished(), step.deadlines_missed()};
}

WorldProcess::WorldProcess(const WorldProcessDef& def, World& world, NodeLink& link, const std::atomic<bool>& stop,
                           std::ostream& err)
    : def_(def), world_(world), link_(link), stop_(stop), err_(err) {}

// Answers joins (world_server/join_desk.h); they come in poll().
void WorldProcess::answer_joins(JoinDesk& desk) {
  // Refusals are said the first 10 times, then every 1000th: a robot (or a
  // stranger) asking again and again filled the log with 990 lines.
  link_.on_join = [this, &desk, refused = uint64_t{0}](uint64_t nonce, uint32_t id, bool ready) mutable {
    const auto a = desk.on_join(nonce, id, ready);
    link_.publish_join_reply(nonce, a.id, ready);
    if (a.joined) spdlog::info("robot {} joined", a.id);
    if (!a.why.empty() && (++refused <= 10 || refused % 1000 == 0)) {
      spdlog::warn("join refused (asked for {}): {}{}", id == JoinDesk::kAnyId ? "any id" : std::to_string(id), a.why,
                   refused == 10 ? " (the next are said every 1000th)" : "");
    }
  };
}

// Until every robot has joined, or the timeout (then we start with those
// present). A robot's join travels on a topic of its own: our frame writer
// and motor reader may not know it yet, and a robot the first frames miss is
// marked absent at once. So we also wait (within the same bound) for those.
void WorldProcess::wait_for_robots(const WorldNode& node) {
  const auto robots = static_cast<uint32_t>(def_.world.robot_count);
  const double t0 = link_.now_s();
  const auto open = [&] { return !stopped() && link_.now_s() - t0 < def_.start_timeout_s; };
  while (open() && node.present_count() < robots) link_.poll(50 * kMs);
  while (open() && link_.lockstep_matched() < node.present_count()) link_.poll(10 * kMs);
  if (!stopped()) {
    spdlog::info("starting with {} of {} robots after {:.2f}s", node.present_count(), robots, link_.now_s() - t0);
  }
}

int WorldProcess::run(util::ProgressLine& progress) {
  const auto robots = static_cast<uint32_t>(def_.world.robot_count);
  World& world = world_;
  WorldNode node(&world, &link_, /*all_present=*/false);
  JoinDesk desk(&node, robots);
  answer_joins(desk);
  spdlog::info("world_server: {} robots, {} ticks, waiting for robots", robots, def_.ticks);
  wait_for_robots(node);
  if (stopped()) {
    err_ << "world_server: stopped before tick 0; " << util::exit_meaning(130) << "\n";
    return 130;
  }
  // A world of none: every robot failed to start (their stderr says why).
  if (node.present_count() == 0) {
    err_ << "world_server: no robot joined within " << def_.start_timeout_s << " s (--start-timeout); "
         << util::exit_meaning(1) << "\n";
    node.publish_final_status();  // the monitor and any robot still starting end too
    link_.wait_for_acks(2000 * kMs);
    return 1;
  }
  const RunStats run = LockstepDriver(link_, node, def_, progress).run(stop_);
  // The last status says the run is over: robots and the monitor exit.
  node.publish_final_status();
  progress.end();
  // Stopped before the run's last tick: 130, as every program.
  const int status = world.tick() < def_.ticks && stopped() ? 130 : 0;
  const std::string done =
      final_line(world.tick(), run, node.rejected_total(), node.late(), link_.dropped_summary(), status);
  spdlog::info("{}", done);
  err_ << done << "\n";
  // The final status must reach everyone before the writer goes: wait
  // until the readers have acknowledged it (bounded).
  link_.wait_for_acks(2000 * kMs);
  return status;
}

}  // namespace swarm::world
