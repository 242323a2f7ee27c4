#pragma once
// Lockstep over a transport that delivers motors on a thread of its own (the
// DDS listener): whichever call completes a tick advances it. The last
// Motor(t) to arrive steps the world and publishes Frame(t+1) right there, so
// a tick costs no hand-off between threads (waking the main thread for each
// motor costs about 25 futex calls and context switches per tick at 50
// robots). Time is fed in by on_timer(): republishing a frame when the wait
// goes quiet, and the deadline after which silent robots are marked absent.
// No locking here: the caller serialises on_motor and on_timer (the bus's
// mutex). No DDS either; the clock is passed in, so tests control time.

#include <cstdint>
#include <functional>

#include "core/bus.h"
#include "world_server/world_node.h"

namespace swarm::world {

class Lockstep : public MotorHandler {
 public:
  struct Def {
    uint64_t ticks = 0;                 // stop once the world reaches this tick
    int64_t deadline_ns = 200'000'000;  // per tick, then the silent are absent
    int64_t republish_ns = 100'000'000; // a quiet wait sends the frame again
  };
  using Clock = std::function<int64_t()>;  // nanoseconds, monotonic

  Lockstep(WorldNode* node, Bus* bus, Def def, Clock now);

  // Publishes the first frame (or finishes at once if there is nothing to do).
  void start();
  void on_motor(const MotorCommand& m) override;
  // Deadline and republishing. Returns nanoseconds until it wants calling
  // again: 0 for at once (no robot present: it stepped one tick) or finished.
  int64_t on_timer();

  bool finished() const { return finished_; }
  uint64_t republished() const { return republished_; }
  uint64_t deadlines_missed() const { return deadlines_missed_; }
  // Called when the number of present robots changed at a tick's end.
  std::function<void(uint32_t present, uint64_t tick)> on_presence;

 private:
  void advance();
  void publish();

  WorldNode* node_;
  Bus* bus_;
  Def def_;
  Clock now_;
  bool finished_ = false;
  int64_t frame_at_ = 0;     // when the current tick's frame first went out
  int64_t sent_at_ = 0;      // when it last went out
  uint32_t last_present_ = 0;
  uint64_t republished_ = 0;
  uint64_t deadlines_missed_ = 0;
};

}  // namespace swarm::world
