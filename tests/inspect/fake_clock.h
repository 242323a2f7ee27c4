#pragma once
// A clock for the inspector's loops that moves only when they sleep or a
// fake (of a SampleSource's poll, a SampleSink's write) says time passed:
// the tests drive it, nothing waits in real time. Whole nanoseconds, so
// that 10 polls of 100 ms are 1 s exactly.

#include <cstdint>
#include <functional>

#include "inspect/loop_clock.h"

namespace swarm::inspect::testing {

class FakeClock : public LoopClock {
 public:
  static constexpr int64_t kWallAtZero = 1'800'000'000'000'000'000;

  int64_t steady_ns() override { return now_; }
  int64_t wall_ns() override { return kWallAtZero + now_; }
  void sleep_ns(int64_t ns) override {
    ++sleeps;
    if (ns > 0) now_ += ns;
    if (on_sleep) on_sleep();
  }
  void advance(int64_t ns) { now_ += ns; }
  double now_s() const { return static_cast<double>(now_) / 1e9; }

  int sleeps = 0;
  std::function<void()> on_sleep;  // after each sleep, e.g. to request a stop

 private:
  int64_t now_ = 0;
};

}  // namespace swarm::inspect::testing
