#pragma once
// Robots killed mid-run (the experiment's `crash { }` entries,
// idl/experiment.proto) and which ones: drawn from the run's seed, so the
// same experiment kills the same robots, in one process and over DDS.
// A robot is down during [at_tick, restart_tick) (restart_tick 0: to the
// run's end). An entry draws its robots among those that no earlier entry
// has down at any tick of its own window, so no robot is killed twice over.

#include <cstdint>
#include <string>
#include <vector>

namespace swarm {

struct CrashDef {
  uint32_t robots = 0;
  uint64_t at_tick = 0;
  uint64_t restart_tick = 0;  // 0: never restarted
};

struct CrashEvent {
  uint64_t at_tick = 0;
  uint64_t restart_tick = 0;
  std::vector<uint32_t> ids;  // ascending
};

// The robots of each entry, in the entries' order. "" or, when an entry
// asks for more robots than are left to kill in its window, why (naming it;
// its index in *bad_entry when given).
std::string plan_crashes(const std::vector<CrashDef>& defs, uint32_t robots, uint64_t seed,
                         std::vector<CrashEvent>* out, size_t* bad_entry = nullptr);

// Whether `robot` is down at `tick` under `plan`.
bool down_at(const std::vector<CrashEvent>& plan, uint32_t robot, uint64_t tick);
// The entry that has `robot` down at `tick`, or null.
const CrashEvent* crash_at(const std::vector<CrashEvent>& plan, uint32_t robot, uint64_t tick);

// "robots 3, 17 and 40 killed at tick 1200000, restarted at 1800000".
std::string describe(const CrashEvent& e);

}  // namespace swarm
