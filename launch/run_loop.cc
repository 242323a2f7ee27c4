#include "launch/run_loop.h"

#include <google/protobuf/util/message_differencer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <vector>

#include <unistd.h>

#include "checkpoint.pb.h"
#include "util/file_io.h"
#include "util/text.h"
#include "experiment/run_summary.h"
#include "launch/one_process.h"
#include "monitor/run_folder.h"
#include "monitor/run_outputs.h"
#include "monitor/view_file.h"
#include "world_server/world_view.h"
#include "monitor/summary.h"
#include "robot_node/genome.h"

namespace swarm::launch {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::string write_checkpoint(const OneProcessSwarm& swarm, monitor::RunOutputs& out,
                             double wall_seconds, const std::string& dir) {
  proto::Checkpoint cp;
  swarm.save(&cp);
  const auto offsets = out.flush();
  cp.set_timeseries_offset(offsets.timeseries);
  cp.set_evaluations_offset(offsets.evaluations);
  cp.set_view_offset(offsets.view);
  cp.set_wall_seconds(wall_seconds);
  std::string bytes;
  if (!cp.SerializeToString(&bytes)) return "cannot serialise the checkpoint";
  return util::write_checked_file_atomically(dir, monitor::kCheckpointFile, bytes);
}

// Nearest-rank quantiles. REQUIRES: !v.empty().
void fill_quantiles(std::vector<double>& v, proto::Quantiles* q) {
  std::sort(v.begin(), v.end());
  auto at = [&](double p) { return v[static_cast<size_t>(p * static_cast<double>(v.size() - 1))]; };
  q->set_p10(at(0.1));
  q->set_median(at(0.5));
  q->set_p90(at(0.9));
  q->set_max(v.back());
}

void fill_gene_stats(const OneProcessSwarm& swarm, proto::GeneStats* out) {
  std::vector<double> w, sigma, tau;
  const robot::EvolutionDef& evo = swarm.setup().robot.evolution;
  for (size_t r = 0; r < swarm.robot_count(); ++r) {
    for (const GenomeRecord& g : swarm.robot(r).population()) {
      for (int i = 0; i < robot::kWeightCount; ++i) {
        w.push_back(std::fabs(g.genes[i]));
        sigma.push_back(g.genes[robot::kSigmaFirst + i]);
      }
      tau.push_back(robot::tau_of(evo, g.genes[robot::kTauGene]));
    }
  }
  if (tau.empty()) return;
  out->set_genomes(tau.size());
  fill_quantiles(w, out->mutable_abs_weight());
  fill_quantiles(sigma, out->mutable_sigma());
  fill_quantiles(tau, out->mutable_tau());
}

proto::RunSummary make_summary(const OneProcessSwarm& swarm, double wall, double tps) {
  proto::RunSummary sum =
      experiment::make_summary(swarm.setup(), swarm.monitor().metrics(), swarm.tick(), wall, tps,
                   swarm.world().total_plants_eaten(), swarm.world().total_collisions());
  fill_gene_stats(swarm, sum.mutable_genes());
  if (const FaultyRadio* f = swarm.faulty_radio()) experiment::set_radio_faults(f->counters(), &sum);
  return sum;
}

}  // namespace

RunExit run_experiment(const experiment::Setup& setup, const RunOptions& opt, const std::atomic<bool>& stop,
                       std::ostream& log) {
  const std::string& dir = setup.out_dir;
  const monitor::RunFolderInfo info = monitor::inspect_run_folder(dir);
  const monitor::RunFolder folder = info.state;
  if (!opt.force) {
    // Files of a run that left no checkpoint (nothing to resume, so with
    // --resume, as the sweep runs, it starts over): not ours to overwrite.
    if (folder == monitor::RunFolder::kEmpty && info.has_run_files && !opt.resume) {
      log << dir << ": holds a run's files but no run to resume (--force overwrites them, or "
                    "choose another --out)\n";
      return kRunRefused;
    }
    if (folder == monitor::RunFolder::kComplete) {
      log << dir << ": this run is already complete (use --force to run it again)\n";
      return opt.resume ? kRunComplete : kRunRefused;
    }
    if (folder == monitor::RunFolder::kPartial && !opt.resume) {
      log << dir << ": holds a stopped run; --resume continues it, --force starts over\n";
      return kRunRefused;
    }
  }
  const bool resuming = opt.resume && !opt.force && folder == monitor::RunFolder::kPartial;

  proto::Checkpoint cp;
  if (resuming) {
    std::string bytes;
    const std::string path = (fs::path(dir) / monitor::kCheckpointFile).string();
    if (auto why = util::read_checked_file(path, &bytes); !why.empty()) {
      log << why << "\n";
      return kRunFailed;
    }
    if (!cp.ParseFromString(bytes)) {
      log << path << ": cannot read the checkpoint\n";
      return kRunFailed;
    }
    // Checkpoints from before output.evaluations and output.compress wrote
    // every row, plain: such a run resumes with --evaluations all.
    auto* made_with = cp.mutable_experiment()->mutable_output();
    if (!made_with->has_evaluations()) made_with->set_evaluations("all");
    if (!made_with->has_compress()) made_with->set_compress("none");
    if (!google::protobuf::util::MessageDifferencer::Equals(cp.experiment(),
                                                            experiment::effective_experiment(setup))) {
      log << dir << ": the checkpoint was made with another experiment setup; "
          << "resume with the same config and flags, or --force to start over\n";
      return kRunRefused;
    }
  }

  // Build first, open files second: a swarm that cannot be built writes
  // nothing. Writes to `out` before open() are dropped (none happen).
  monitor::RunOutputs out;
  std::unique_ptr<OneProcessSwarm> swarm;
  try {
    swarm = std::make_unique<OneProcessSwarm>(setup, &out);
  } catch (const std::exception& e) {
    log << "cannot build the swarm: " << e.what() << "\n";
    return kRunRefused;
  }
  const monitor::OutputOffsets at{cp.timeseries_offset(), cp.evaluations_offset(), cp.view_offset()};
  if (auto why = out.open(dir, setup.outputs, resuming, at); !why.empty()) {
    log << why << "\n";
    return kRunFailed;
  }
  const uint64_t view_every = setup.outputs.view_every;
  if (view_every > 0) {
    proto::ViewHeader header;
    header.set_robots(static_cast<uint32_t>(setup.world.robot_count));
    header.set_every(view_every);
    monitor::save_shape(world::arena_shape(setup.world), header.mutable_shape());
    *header.mutable_experiment() = experiment::effective_experiment(setup);
    if (auto why = out.open_view(header); !why.empty()) {
      log << why << "\n";
      return kRunFailed;
    }
  }
  double wall_before = 0.0;
  if (resuming) {
    if (auto why = swarm->restore(cp); !why.empty()) {
      log << dir << "/" << monitor::kCheckpointFile << ": " << why << "\n";
      return kRunFailed;
    }
    wall_before = cp.wall_seconds();
    log << "resuming " << dir << " at tick " << swarm->tick() << "\n";
  }

  if (setup.outputs.wants_view(swarm->tick()) && !resuming) out.write_view(swarm->view());
  const uint64_t start_tick = swarm->tick();
  const auto t0 = Clock::now();
  auto last_progress = t0;
  const bool tty = isatty(STDERR_FILENO);
  auto seconds_since = [](Clock::time_point a) {
    return std::chrono::duration<double>(Clock::now() - a).count();
  };
  auto print_progress = [&](bool final_line) {
    const double el = seconds_since(t0);
    const double tps = el > 0 ? (swarm->tick() - start_tick) / el : 0.0;
    const double eta = tps > 0 ? (setup.ticks - swarm->tick()) / tps : -1;
    const auto& m = swarm->monitor().metrics();
    char line[256];
    std::snprintf(line, sizeof line,
                  "tick %llu/%llu (%.1f%%)  %.0f ticks/s  ETA %s  F=%.3f  mean tau=%.0f  evals=%llu",
                  static_cast<unsigned long long>(swarm->tick()),
                  static_cast<unsigned long long>(setup.ticks),
                  100.0 * swarm->tick() / setup.ticks, tps, util::format_duration(eta).c_str(),
                  m.current_fitness(), m.current_mean_tau(),
                  static_cast<unsigned long long>(m.evaluations()));
    if (tty) log << "\r" << line << "\x1b[K" << (final_line ? "\n" : "") << std::flush;
    else log << line << "\n" << std::flush;
  };

  const double progress_every = tty ? opt.progress_seconds : 10 * opt.progress_seconds;
  auto stop_requested = [&] {
    return stop.load(std::memory_order_relaxed) ||
           (opt.stop_at_tick > 0 && swarm->tick() >= opt.stop_at_tick);
  };
  while (swarm->tick() < setup.ticks && !stop_requested()) {
    swarm->step();
    const uint64_t t = swarm->tick();
    if (setup.outputs.wants_view(t)) out.write_view(swarm->view());
    if (setup.checkpoint_every > 0 && t % setup.checkpoint_every == 0 && t < setup.ticks) {
      if (auto why = write_checkpoint(*swarm, out, wall_before + seconds_since(t0), dir);
          !why.empty()) {
        log << "\n" << why << "\n";
        return kRunFailed;
      }
    }
    if (opt.progress && (t & 1023) == 0 && seconds_since(last_progress) >= progress_every) {
      last_progress = Clock::now();
      print_progress(false);
    }
  }
  const double elapsed = seconds_since(t0);
  if (opt.progress) print_progress(true);
  const bool complete = swarm->tick() >= setup.ticks;
  if (complete) swarm->finish();
  if (auto why = write_checkpoint(*swarm, out, wall_before + elapsed, dir); !why.empty()) {
    log << why << "\n";
    return kRunFailed;
  }
  const double tps = elapsed > 0 ? (swarm->tick() - start_tick) / elapsed : 0.0;
  const auto summary = make_summary(*swarm, wall_before + elapsed, tps);
  out.close();
  if (auto why = util::write_file_atomically(dir, monitor::kSummaryFile, monitor::to_json(summary));
      !why.empty()) {
    log << why << "\n";
    return kRunFailed;
  }
  if (!complete) {
    log << "stopped at tick " << swarm->tick() << "; continue with --resume\n";
    return kRunStopped;
  }
  log << "done: " << swarm->tick() << " ticks in " << util::format_duration(elapsed) << " ("
      << static_cast<long long>(tps) << " ticks/s), plateau F_W=" << summary.overall().plateau()
      << ", convergence " << summary.overall().convergence_ticks() << " ticks -> " << dir << "\n";
  return kRunComplete;
}

}  // namespace swarm::launch
