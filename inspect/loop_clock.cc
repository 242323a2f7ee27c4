#include "inspect/loop_clock.h"

#include <chrono>
#include <thread>

#include "util/wall_clock.h"

namespace swarm::inspect {
namespace {

class SystemClock : public LoopClock {
 public:
  int64_t steady_ns() override {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  int64_t wall_ns() override { return util::wall_ns(); }
  void sleep_ns(int64_t ns) override {
    if (ns > 0) std::this_thread::sleep_for(std::chrono::nanoseconds(ns));
  }
};

}  // namespace

LoopClock& system_clock() {
  static SystemClock clock;
  return clock;
}

}  // namespace swarm::inspect
