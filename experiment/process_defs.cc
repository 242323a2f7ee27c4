#include "experiment/process_defs.h"

#include "experiment/run_summary.h"

namespace swarm::experiment {

world::WorldProcessDef world_process_def(const Setup& s) {
  world::WorldProcessDef d;
  d.world = s.world;
  d.ticks = s.ticks;
  return d;
}

robot::RobotProcessDef robot_process_def(const Setup& s) {
  robot::RobotProcessDef d;
  d.robots = static_cast<uint32_t>(s.world.robot_count);
  d.ticks = s.ticks;
  d.seed = s.seed;
  d.robot = s.robot;
  d.gossip = s.gossip;
  d.faults = s.faults;
  d.out_dir = s.out_dir;
  plan_crashes(s.crashes, d.robots, s.seed, &d.crashes);
  return d;
}

monitor::MonitorProcessDef monitor_process_def(const Setup& s) {
  monitor::MonitorProcessDef d;
  d.robots = static_cast<uint32_t>(s.world.robot_count);
  d.ticks = s.ticks;
  d.metrics = s.metrics;
  d.phases = s.world.schedule;
  d.outputs = s.outputs;
  d.out_dir = s.out_dir;
  d.experiment = effective_experiment(s);
  d.limits = report_limits(s);
  d.faults = s.faults.any();
  return d;
}

monitor::MonitorProcess::Summarize summarize(const Setup& s) {
  return [s](const monitor::MonitorResult& r) {
    auto sum = make_summary(s, *r.metrics, r.ticks_done, r.wall_s, r.wall_s > 0 ? r.ticks_done / r.wall_s : 0,
                            r.plants_eaten, r.collisions);
    if (r.faults) set_radio_faults(*r.faults, &sum);
    return sum;
  };
}

}  // namespace swarm::experiment
