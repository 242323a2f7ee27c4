#pragma once
#include <chrono>
#include <functional>

#include "core/messages.h"

namespace swarm::dds::testing {

// Polls `step` until `done` holds or `seconds` pass; true if done. Each
// step blocks in a DDS wait, so this is not a sleep standing in for
// synchronisation: it waits for the condition, with a bound.
inline bool eventually(const std::function<void()>& step, const std::function<bool()>& done,
                       double seconds = 10.0) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    step();
  }
  return true;
}

// A report of `robot`, honest in form (tick 7, tau 64).
inline EvaluationReport report_of(uint32_t robot) {
  EvaluationReport r;
  r.robot_id = robot;
  r.tick = 7;
  r.tau = 64;
  return r;
}

}  // namespace swarm::dds::testing
