#pragma once
// When a robot of the distributed swarm stops waiting for its world
// (apps/robot_node.cpp). It hears the world by its frames and sees whether
// the world's frame writer is matched to it (DDS unmatches a killed or
// frozen world when its lease ends).
// - Before the first frame the world may still be waiting for slower robots
//   (up to its --start-timeout, longer than our idle bound): while its
//   writer stays matched it counts as alive.
// - After the run's last tick, a final status that never came (the world
//   waits a bounded time for acknowledgements, then exits) is not a fault:
//   the writer gone or silence ends the run quietly.
// - Otherwise `idle` seconds without a frame: the world is gone.
// Pure: the caller gives the counts and the time.

#include <cstdint>

#include "core/liveness.h"

namespace swarm::robot {

class WorldWatch {
 public:
  enum class Verdict { kRunning, kLastTickAnswered, kWorldGone };

  // `ticks`: the run's length; `idle_s`: the silence that means gone.
  WorldWatch(uint64_t ticks, double idle_s, double now_s)
      : ticks_(ticks), idle_(idle_s), world_(idle_s, idle_s, now_s) {}

  // `frames`: frames answered so far; `writer_matched`: the world's frame
  // writer is matched to us now.
  Verdict observe(uint64_t frames, bool writer_matched, double now_s) {
    if (frames == 0 && writer_matched) ++waited_;  // each such look is news
    world_.observe(frames + waited_, now_s);
    const bool silent = world_.silent(now_s);
    if (frames >= ticks_ && (silent || !writer_matched)) return Verdict::kLastTickAnswered;
    return silent ? Verdict::kWorldGone : Verdict::kRunning;
  }
  double idle_seconds() const { return idle_; }

 private:
  uint64_t ticks_;
  double idle_;
  Liveness world_;
  uint64_t waited_ = 0;
};

}  // namespace swarm::robot
