#include "monitor/monitor_process.h"

#include <spdlog/spdlog.h>

#include <ostream>

#include "core/liveness.h"
#include "monitor/monitor_checkpoint.h"
#include "monitor/monitor_lines.h"
#include "monitor/run_folder.h"
#include "monitor/status_watch.h"
#include "monitor/summary.h"
#include "util/file_io.h"

namespace swarm::monitor {
namespace {

constexpr int64_t kMs = 1'000'000;  // nanoseconds

// How the watch ended.
enum class End { kFinished, kStopped, kWorldGone };

struct WatchBounds {
  double wait_reports_s, idle_s, start_s;
};

// Until the world says the run is over, we are stopped, or the world goes
// silent: metrics and files come from the handlers; this loop takes ticks
// whose reports do not all come, late, and keeps the live line.
End watch_run(NodeLink& link, MonitorNode& node, StatusWatch& watch, uint32_t robots, const WatchBounds& b,
              const std::atomic<bool>& stop, util::ProgressLine& progress, const std::function<void()>& each_second) {
  const double t0 = link.now_s();
  const auto since = [&](double t) { return link.now_s() - t; };
  Liveness world(b.start_s, b.idle_s, 0.0);
  ReportWait report_wait(b.wait_reports_s);
  LiveLine live;
  double last_line = link.now_s();
  double last_checkpoint = link.now_s();
  End end = End::kFinished;
  while (!stop.load(std::memory_order_relaxed) && !watch.finished) {
    link.poll(100 * kMs);
    world.observe(watch.count, since(t0));
    if (world.silent(since(t0))) {
      end = End::kWorldGone;
      break;
    }
    const size_t waiting = node.statuses_waiting();
    if (report_wait.overdue(waiting, since(t0))) {
      spdlog::warn("took {} ticks without all their reports", waiting);
      node.force_pending();
    }
    if (since(last_checkpoint) >= 1.0) {
      last_checkpoint = link.now_s();
      each_second();
    }
    if (progress.due()) {
      const double dt = since(last_line);
      last_line = link.now_s();
      LiveNumbers n;
      n.tick = watch.last.tick;
      n.present = watch.last.robots_present;
      n.robots = robots;
      n.fitness = node.metrics().current_fitness();
      n.mean_tau = node.metrics().current_mean_tau();
      n.gossip_sent_total = node.metrics().gossip_sent_total();
      n.gossip_loss = watch.links.loss();
      n.reports = node.counters().reports;
      n.ticks = watch.ticks.summary(1);
      watch.ticks.reset();
      progress.show(live.next(n, dt));
    }
  }
  // Whatever is still on its way (reports sent just before the end): at
  // most 5 polls of 50 ms, stopping at the first that brings nothing.
  for (int i = 0; i < 5 && link.poll(50 * kMs) > 0; ++i) {
  }
  if (end == End::kFinished && !watch.finished) end = End::kStopped;
  return end;
}

}  // namespace

MonitorProcess::MonitorProcess(const MonitorProcessDef& def, Summarize summarize, const std::atomic<bool>& stop,
                               std::ostream& err)
    : def_(def), summarize_(std::move(summarize)), stop_(stop), err_(err) {}

int MonitorProcess::open(std::function<double()> now_s) {
  // A checkpoint in the run folder: a monitor of this run died; go on.
  FoundCheckpoint resume;
  int exit_code = 1;
  if (auto why = find_monitor_checkpoint(def_.out_dir, def_.experiment, def_.robots, &resume, &exit_code);
      !why.empty()) {
    err_ << "monitor: " << why << "\n";
    return exit_code;
  }
  if (auto why = out_.open(def_.out_dir, def_.outputs, resume.found, resume.at); !why.empty()) {
    err_ << "monitor: " << why << "\n";
    return 1;
  }
  node_.emplace(def_.robots, def_.metrics, def_.phases, &out_);
  if (resume.found) {
    node_->resume(resume.state);
    spdlog::info("resumed from the checkpoint at tick {} ({} reports written)", resume.state.taken_tick,
                 resume.state.released);
  }
  // Samples are untrusted here: implausible reports, and ticks from the
  // far future, are dropped and counted (issue 17).
  node_->set_report_limits(def_.limits);
  const double started = now_s();
  node_->bound_ticks([now_s, started] { return now_s() - started; });
  return 0;
}

int MonitorProcess::run(NodeLink& link, util::ProgressLine& progress) {
  MonitorNode& node = *node_;
  RunOutputs& out = out_;
  // Files flushed first, then the state that matches them.
  const auto checkpoint = [&] {
    const auto at = out.flush();
    if (auto why = write_monitor_checkpoint(def_.out_dir, def_.experiment, node.resume_state(), at); !why.empty()) {
      spdlog::error("checkpoint: {}", why);
    }
  };
  StatusWatch watch;
  watch.run_ticks = def_.ticks;
  watch.plausible = [&node](uint64_t tick) { return node.plausible_tick(tick); };
  node.set_run_ticks(def_.ticks);
  link.add(static_cast<ReportHandler*>(&node));
  link.add(static_cast<StatusHandler*>(&node));
  link.add(static_cast<StatusHandler*>(&watch));
  const NodeLink::HandlersGuard guard{link};
  link.on_robot_stats = [&watch](const RobotStats& s) { watch.links.on_stats(s); };

  const double t0 = link.now_s();
  const End end = watch_run(link, node, watch, def_.robots, {def_.wait_reports_s, def_.idle_s, def_.start_s},
                            stop_, progress, checkpoint);
  if (end == End::kWorldGone) {
    progress.end();
    const std::string why = watch.count == 0 ? "no world server within " + std::to_string(static_cast<uint64_t>(def_.start_s)) + " s"
                                             : "no status from the world for " +
                                                   std::to_string(static_cast<uint64_t>(def_.idle_s)) + " s: the world is gone";
    spdlog::warn("{}", why);
    err_ << "monitor: " << why << "; the files hold what came, to tick " << watch.last.tick << "\n";
  }
  const uint64_t ticks_done = watch.finished ? watch.last.tick + 1 : watch.last.tick;
  node.finish(ticks_done);
  checkpoint();  // the run's end: a monitor started again finds it done
  MonitorResult result;
  result.metrics = &node.metrics();
  result.ticks_done = ticks_done;
  result.wall_s = link.now_s() - t0;
  result.plants_eaten = watch.last.plants_eaten_total;
  result.collisions = watch.last.collisions_total;
  // Each robot's FaultyRadio counts, as its latest stats said.
  const FaultCounters faults = watch.links.fault_totals();
  if (def_.faults) result.faults = &faults;
  const proto::RunSummary summary = summarize_(result);
  out.close();
  if (auto why = util::write_file_atomically(def_.out_dir, kSummaryFile, to_json(summary)); !why.empty()) {
    err_ << "monitor: " << why << "\n";
    return 1;
  }
  progress.end();
  const int status = end == End::kWorldGone ? 1 : watch.finished ? 0 : 130;
  err_ << final_line(ticks_done, node.counters(), link.dropped_summary(), summary.overall().plateau(), def_.out_dir,
                     status)
       << "\n";
  return status;
}

}  // namespace swarm::monitor
