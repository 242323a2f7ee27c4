#pragma once
// What the world program (apps/world_server.cpp) says: its progress line
// while the lockstep runs, and its final line.

#include <cstdint>
#include <string>

namespace swarm::world {

struct RunStats {
  double seconds = 0;
  uint64_t republished = 0, deadlines_missed = 0;
};

// "tick 1200/30000  640 ticks/s  robots present 49/50  ETA 45s", the rate
// over the `seconds` since tick 0.
std::string progress_line(uint64_t tick, uint64_t ticks, double seconds, uint32_t present, uint32_t robots);

// The ticks done, their rate, what the lockstep met on the way, what was
// dropped (`malformed`: the bus's words, DdsBus::dropped_summary), and the
// exit status with its meaning.
std::string final_line(uint64_t ticks_done, const RunStats& run, uint64_t motors_rejected, uint64_t late_motors,
                       const std::string& malformed, int exit_status);

}  // namespace swarm::world
