#pragma once
// swarm_inspect's watch (docs/inspect.md): every command but replay. It
// reads a SampleSource (core/sample_source.h; dds/dds_inspector.h in the
// program) until --seconds, a stop request, echo's --count, or 10 s (or
// --seconds) without a participant of the swarm; feeds every sample to the
// views, echoes it (echo) or records it (record, flushed after every poll);
// reads the busy topics of hz and bw in bursts (--duty); and prints the
// command's view, once a second in place without --seconds, once at the
// end. Time, sleeping (the source's poll waits) and the stop request are
// handed in, so that its tests run on a clock of their own.

#include <atomic>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "core/sample_source.h"
#include "inspect/command.h"
#include "inspect/loop_clock.h"

namespace swarm::inspect {

// How long each poll of the source waits for samples: the loop's tick.
inline constexpr int64_t kWatchPollNs = 100'000'000;
// How long to wait for a swarm without --seconds.
inline constexpr double kNoSwarmAfterS = 10.0;

struct WatchDef {
  InspectOptions options;
  uint32_t domain = 0;              // named when no swarm is seen, and in a recording
  std::vector<std::string> topics;  // what the source reads (topics_for)
  uint32_t gossip_receivers = 0;    // gossip read: that to robots below this (0: all)
  bool out_tty = false;             // `out` is a terminal: the view refreshes in place
  bool err_tty = false;             // `err` is a terminal: record's progress line
};

// Exit status: 0 done; 1 no swarm seen or a recording that cannot be
// written. Views and samples go to `out`, reasons to `err`. Exceptions of
// the source (a DDS failure) pass through.
int watch(const WatchDef& def, SampleSource& source, LoopClock& clock, const std::atomic<bool>& stop,
          std::ostream& out, std::ostream& err);

}  // namespace swarm::inspect
