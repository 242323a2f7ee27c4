// monitor: watches the distributed swarm (DESIGN.md §1). Subscribes to the
// robots' evaluation reports and the world's status, writes the same
// timeseries.csv, evaluations.csv and summary.json as the one-process run,
// and shows a live line: tick, ticks/s, robots present, swarm fitness, mean
// tau, gossip messages per second. Checkpoints each second: started again on
// the same run folder after a crash, it continues (monitor/monitor_checkpoint.h).
#include <chrono>
#include <functional>

#include "apps/process.h"
#include "util/progress_line.h"
#include "dds/dds_bus.h"
#include "util/file_io.h"
#include "core/identity.h"
#include "core/liveness.h"
#include "experiment/run_summary.h"
#include "monitor/monitor_checkpoint.h"
#include "monitor/monitor_lines.h"
#include "monitor/monitor_node.h"
#include "monitor/run_folder.h"
#include "monitor/run_outputs.h"
#include "monitor/status_watch.h"
#include "monitor/summary.h"

namespace {

using Clock = std::chrono::steady_clock;
using swarm::apps::since;
using swarm::dds::DdsBus;

constexpr const char* kUsage = R"(usage: monitor [options]

The monitor of the distributed swarm: metrics and run files from the robots'
evaluation reports and the world's status, and a live status line.

)";
constexpr const char* kUsageTail = R"(  --wait-reports-ms MS  how long a tick may wait for its reports before it is
                    taken without them (a robot died with one in flight;
                    default 2000)
  --idle-timeout S  the world is gone when no status came for S seconds
                    (default 30): the files are closed with what came, and the
                    monitor exits 1
  --start-timeout S how long to wait for the world's first status (default
                    300: the world waits up to 120 s for its robots)
  --quiet           no live line
  --help            this text
It writes <run folder>/monitor_checkpoint.pb each second, after flushing its
files. Started again on a run folder that holds one (made with the same
experiment), it truncates the files to where the checkpoint was and goes on:
the robots replay their last reports to it (up to 1,000 each), so a monitor
killed and restarted within that many reports loses and repeats nothing.
Exit status: 0 the world finished, 1 failed or the world gone, 2 bad input,
130 stopped first.
)";

using Watch = swarm::monitor::StatusWatch;

struct Bounds {
  uint64_t wait_reports_ms = 2000, idle_s = 30, start_s = 300;
};

// How the watch ended.
enum class End { kFinished, kStopped, kWorldGone };

// Until the world says the run is over, we are stopped, or the world goes
// silent: metrics and files come from the handlers; this loop takes ticks
// whose reports do not all come, late, and keeps the live line.
End watch_run(DdsBus& bus, swarm::monitor::MonitorNode& node, Watch& watch,
              uint32_t robots, const Bounds& b, swarm::util::ProgressLine& progress,
              const std::function<void()>& each_second) {
  const auto t0 = Clock::now();
  swarm::Liveness world(static_cast<double>(b.start_s), static_cast<double>(b.idle_s), 0.0);
  swarm::monitor::ReportWait report_wait(static_cast<double>(b.wait_reports_ms) / 1000.0);
  swarm::monitor::LiveLine live;
  auto last_line = Clock::now();
  auto last_checkpoint = Clock::now();
  End end = End::kFinished;
  while (!swarm::util::stop_requested() && !watch.finished) {
    bus.poll(DDS_MSECS(100));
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
      last_checkpoint = Clock::now();
      each_second();
    }
    if (progress.due()) {
      const double dt = since(last_line);
      last_line = Clock::now();
      swarm::monitor::LiveNumbers n;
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
  for (int i = 0; i < 5 && bus.poll(DDS_MSECS(50)) > 0; ++i) {}
  if (end == End::kFinished && !watch.finished) end = End::kStopped;
  return end;
}

}  // namespace

int main(int argc, char** argv) {
  swarm::util::Flags flags(swarm::apps::process_flag_names({"wait-reports-ms", "idle-timeout", "start-timeout"}),
                     swarm::apps::process_bool_flag_names({"quiet"}));
  if (auto err = flags.parse(argc, argv); !err.empty()) {
    std::cerr << "monitor: " << err << "\n";
    return 2;
  }
  if (flags.help()) {
    std::cout << kUsage << swarm::apps::kProcessFlagsHelp << kUsageTail;
    return 0;
  }
  swarm::apps::ProcessSetup ps;
  if (!swarm::apps::load_process_setup(flags, "monitor", &ps) ||
      !swarm::apps::set_security_identity("monitor", "monitor", &ps.net)) {
    return 2;
  }
  Bounds bounds;
  if (!swarm::util::parse_u64(flags.get("wait-reports-ms", "2000"), &bounds.wait_reports_ms) ||
      !swarm::util::parse_u64(flags.get("idle-timeout", "30"), &bounds.idle_s) || bounds.idle_s == 0 ||
      !swarm::util::parse_u64(flags.get("start-timeout", "300"), &bounds.start_s)) {
    std::cerr << "monitor: --wait-reports-ms, --idle-timeout (>= 1) and --start-timeout take "
                 "whole numbers\n";
    return 2;
  }
  const auto& setup = ps.setup;
  swarm::apps::setup_logging(flags, setup.out_dir, "monitor");
  swarm::util::install_stop_handlers();
  const auto robots = static_cast<uint32_t>(setup.world.robot_count);

  try {
    // A checkpoint in the run folder: a monitor of this run died; go on.
    const auto experiment = swarm::experiment::effective_experiment(setup);
    swarm::monitor::FoundCheckpoint resume;
    int exit_code = 1;
    if (auto why = swarm::monitor::find_monitor_checkpoint(setup.out_dir, experiment, robots, &resume,
                                                           &exit_code);
        !why.empty()) {
      std::cerr << "monitor: " << why << "\n";
      return exit_code;
    }
    const bool resuming = resume.found;
    swarm::monitor::RunOutputs out;
    if (auto why = out.open(setup.out_dir, setup.outputs, resuming, resume.at); !why.empty()) {
      std::cerr << "monitor: " << why << "\n";
      return 1;
    }
    swarm::monitor::MonitorNode node(robots, setup.metrics, setup.world.schedule, &out);
    if (resuming) {
      node.resume(resume.state);
      spdlog::info("resumed from the checkpoint at tick {} ({} reports written)",
                   resume.state.taken_tick, resume.state.released);
    }
    // Samples are untrusted here: implausible reports, and ticks from the
    // far future, are dropped and counted (issue 17).
    node.set_report_limits(swarm::experiment::report_limits(setup));
    const auto started = Clock::now();
    node.bound_ticks([started] { return since(started); });
    // Files flushed first, then the state that matches them.
    const auto checkpoint = [&] {
      const auto at = out.flush();
      if (auto why = swarm::monitor::write_monitor_checkpoint(setup.out_dir, experiment,
                                                              node.resume_state(), at);
          !why.empty()) {
        spdlog::error("checkpoint: {}", why);
      }
    };
    DdsBus bus(swarm::dds::Role::kMonitor, {swarm::dds::body_domain(ps.domain), ps.net, robots, true,
                                      swarm::format_identity(swarm::this_process("monitor"))});
    Watch watch;
    watch.run_ticks = setup.ticks;
    watch.plausible = [&node](uint64_t tick) { return node.plausible_tick(tick); };
    node.set_run_ticks(setup.ticks);
    bus.add(static_cast<swarm::ReportHandler*>(&node));
    bus.add(static_cast<swarm::StatusHandler*>(&node));
    bus.add(static_cast<swarm::StatusHandler*>(&watch));
    bus.on_robot_stats = [&watch](const swarm::RobotStats& s) { watch.links.on_stats(s); };

    swarm::util::ProgressLine progress(flags.has("quiet"));
    const auto t0 = Clock::now();
    const End end = watch_run(bus, node, watch, robots, bounds, progress, checkpoint);
    if (end == End::kWorldGone) {
      progress.end();
      const std::string why = watch.count == 0
                                  ? "no world server within " + std::to_string(bounds.start_s) + " s"
                                  : "no status from the world for " + std::to_string(bounds.idle_s) +
                                        " s: the world is gone";
      spdlog::warn("{}", why);
      std::cerr << "monitor: " << why << "; the files hold what came, to tick "
                << watch.last.tick << "\n";
    }
    const uint64_t ticks_done = watch.finished ? watch.last.tick + 1 : watch.last.tick;
    node.finish(ticks_done);
    checkpoint();  // the run's end: a monitor started again finds it done
    const double wall = since(t0);
    auto summary = swarm::experiment::make_summary(
        setup, node.metrics(), ticks_done, wall, wall > 0 ? ticks_done / wall : 0,
        watch.last.plants_eaten_total, watch.last.collisions_total);
    // Each robot's FaultyRadio counts, as its latest stats said.
    if (setup.faults.any()) swarm::experiment::set_radio_faults(watch.links.fault_totals(), &summary);
    out.close();
    if (auto why = swarm::util::write_file_atomically(setup.out_dir, swarm::monitor::kSummaryFile,
                                                         swarm::monitor::to_json(summary));
        !why.empty()) {
      std::cerr << "monitor: " << why << "\n";
      return 1;
    }
    progress.end();
    const int status = end == End::kWorldGone ? 1 : watch.finished ? 0 : 130;
    std::cerr << swarm::monitor::final_line(ticks_done, node.counters(), bus.dropped_summary(),
                                            summary.overall().plateau(), setup.out_dir, status)
              << "\n";
    return status;
  } catch (const std::exception& e) {
    spdlog::error("monitor: {}", e.what());
    std::cerr << "monitor: " << e.what() << "\n";
    return 1;
  }
}
