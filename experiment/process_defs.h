#pragma once
// An experiment's Setup as each process of the distributed swarm takes it:
// what the world_server, robot_node and monitor programs (and the tests
// that run them over a MemoryNet) give their process classes before the
// program's own flags add theirs.

#include "experiment/experiment.h"
#include "monitor/monitor_process.h"
#include "robot_node/robot_process.h"
#include "world_server/world_process.h"

namespace swarm::experiment {

world::WorldProcessDef world_process_def(const Setup& s);
// With the crash plan drawn (make_setup has checked it draws).
robot::RobotProcessDef robot_process_def(const Setup& s);
monitor::MonitorProcessDef monitor_process_def(const Setup& s);
// summary.json from a monitor's result: make_summary and the radio's faults.
monitor::MonitorProcess::Summarize summarize(const Setup& s);

}  // namespace swarm::experiment
