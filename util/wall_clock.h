#pragma once
// The clocks. Wall-clock time in nanoseconds since the epoch. Wall, not steady: the
// stamps it makes are compared across processes (a gossip sample's send
// time at its receiver, a recording's start); on one host they share the
// clock, across hosts they are as good as NTP.

#include <chrono>
#include <cstdint>

namespace swarm::util {

inline int64_t wall_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// Seconds on the steady clock (any epoch): what a process waits and times by.
inline double steady_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace swarm::util
