#include "experiment/run_summary.h"

#include <vector>

#include "core/crash_plan.h"
#include "monitor/summary.h"

#ifndef SWARM_GIT_REVISION
#define SWARM_GIT_REVISION "unknown"
#endif

namespace swarm::experiment {

void set_radio_faults(const FaultCounters& c, proto::RunSummary* sum) {
  auto* out = sum->mutable_radio_faults();
  out->set_sent(c.sent);
  out->set_dropped_loss(c.dropped_loss);
  out->set_dropped_down(c.dropped_down);
  out->set_dropped_partition(c.dropped_partition);
  out->set_duplicated(c.duplicated);
  out->set_reordered(c.reordered);
  out->set_delivered(c.delivered);
}

const char* git_revision() { return SWARM_GIT_REVISION; }

proto::RunSummary make_summary(const Setup& s, const monitor::SwarmMetrics& m, uint64_t ticks_done,
                               double wall, double tps, uint64_t plants, uint64_t collisions) {
  proto::RunSummary sum;
  sum.set_name(s.name);
  sum.set_seed(s.seed);
  sum.set_tau_mode(tau_label(s.robot.evolution));
  sum.set_ticks_planned(s.ticks);
  sum.set_ticks_done(ticks_done);
  sum.set_complete(ticks_done >= s.ticks);
  sum.set_wall_seconds(wall);
  sum.set_ticks_per_second(tps);
  sum.set_evaluations(m.evaluations());
  sum.set_final_fitness(m.current_fitness());
  sum.set_final_mean_tau(m.current_mean_tau());
  monitor::fill_phase(m.overall(ticks_done), sum.mutable_overall());
  for (const auto& p : m.per_phase(ticks_done)) monitor::fill_phase(p, sum.add_phases());
  sum.set_git_revision(git_revision());
  *sum.mutable_config() = effective_experiment(s);
  sum.set_robots(static_cast<uint32_t>(s.world.robot_count));
  sum.set_plants_eaten(plants);
  sum.set_collisions(collisions);
  std::vector<CrashEvent> crashes;
  plan_crashes(s.crashes, static_cast<uint32_t>(s.world.robot_count), s.seed, &crashes);  // checked in make_setup
  for (const auto& c : crashes) {
    auto* r = sum.add_crashes();
    r->set_at_tick(c.at_tick);
    r->set_restart_tick(c.restart_tick);
    for (uint32_t id : c.ids) r->add_robots(id);
  }
  return sum;
}

}  // namespace swarm::experiment
