#pragma once
// Is a tick that another process sent us plausible? Received samples are
// untrusted (issue 17: one forged frame or status from the far future left
// every robot absent, or ended the run). Our view of time is the latest
// tick we accepted and when we accepted it: no honest swarm steps faster
// than `max_rate` ticks a second, so a sample may be ahead of that by at
// most `slack` ticks plus what the swarm could have stepped since. Anything
// further is refused (the caller counts it), never trusted.
// Pure: the caller gives the time, so tests need no clock.

#include <cstdint>

namespace swarm {

class TickBound {
 public:
  // The fastest lockstep over DDS runs ~5,000 ticks/s on this machine (10
  // robots); only the processes over DDS bound ticks, and 100,000 a second
  // is far above any of them.
  static constexpr double kMaxRate = 100'000.0;
  static constexpr uint64_t kSlack = 100;  // as newscast's future_tolerance

  // Anchored: the receiver knows the swarm was at `tick` at `now_s` (0 at
  // its start; a checkpoint's tick when it resumes).
  TickBound(uint64_t tick, double now_s, uint64_t slack = kSlack, double max_rate = kMaxRate)
      : tick_(tick), at_(now_s), slack_(slack), max_rate_(max_rate) {}

  // The furthest tick plausible at `now_s`.
  uint64_t limit(double now_s) const {
    const double since = now_s > at_ ? now_s - at_ : 0.0;
    const double ahead = static_cast<double>(slack_) + since * max_rate_;
    if (ahead >= static_cast<double>(UINT64_MAX - tick_)) return UINT64_MAX;
    return tick_ + static_cast<uint64_t>(ahead);
  }
  bool plausible(uint64_t tick, double now_s) const { return tick <= limit(now_s); }

  // Whether `tick` is plausible; if it is and ahead of our view, it becomes
  // our view of time.
  bool accept(uint64_t tick, double now_s) {
    if (!plausible(tick, now_s)) return false;
    if (tick >= tick_) {
      tick_ = tick;
      at_ = now_s;
    }
    return true;
  }
  uint64_t tick() const { return tick_; }

 private:
  uint64_t tick_;
  double at_;
  uint64_t slack_;
  double max_rate_;
};

}  // namespace swarm
