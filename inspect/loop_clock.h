#pragma once
// The time swarm_inspect's loops (inspect/watch.h, inspect/replay.h) go by,
// injected so that their tests drive a clock of their own instead of
// waiting: a steady clock for how long a watch or a replay has run and its
// pace, the wall clock for what is stamped into files, and sleeping.

#include <cstdint>

namespace swarm::inspect {

class LoopClock {
 public:
  virtual ~LoopClock() = default;
  // Nanoseconds on a steady clock (any origin).
  virtual int64_t steady_ns() = 0;
  // Nanoseconds since the epoch (a recording's start).
  virtual int64_t wall_ns() = 0;
  // Sleeps `ns` (none for ns <= 0).
  virtual void sleep_ns(int64_t ns) = 0;
};

// The process's: std::chrono::steady_clock, the system clock, and
// std::this_thread::sleep_for.
LoopClock& system_clock();

}  // namespace swarm::inspect
