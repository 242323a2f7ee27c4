#pragma once
// Is the other side still there? A process that hears from a peer only by
// its messages (a robot from the world's frames, the monitor from its
// statuses) calls it gone when no message came for `idle` seconds since the
// last one, or for `start` seconds before the first. Pure: the caller gives
// the time, so tests need no clock.

#include <cstdint>

namespace swarm {

class Liveness {
 public:
  Liveness(double start_seconds, double idle_seconds, double now)
      : start_(start_seconds), idle_(idle_seconds), since_(now) {}

  // `seen`: how many messages so far; the peer lives while it grows.
  void observe(uint64_t seen, double now) {
    if (seen != seen_) {
      seen_ = seen;
      since_ = now;
    }
  }
  bool heard() const { return seen_ != 0; }
  bool silent(double now) const { return now - since_ > (heard() ? idle_ : start_); }

 private:
  double start_, idle_;
  double since_;       // the last change, or the start
  uint64_t seen_ = 0;
};

}  // namespace swarm
