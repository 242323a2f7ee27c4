#pragma once
// swarm_inspect replay FILE (docs/inspect.md): a recording (inspect/
// recording.h) back onto a domain through a SampleSink (core/sample_sink.h;
// dds/dds_replayer.h in the program), paced by the recorder's receive times
// (x the rate), after waiting (bounded) for someone to replay to. Time,
// sleeping and the stop request are handed in, so that its tests run on a
// clock of their own.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "core/sample_sink.h"
#include "inspect/loop_clock.h"

namespace swarm::inspect {

// How long a lagging reliable reader may hold up one sample before the
// sample is named and left out (docs/inspect.md).
inline constexpr int64_t kReplayPatienceNs = 30'000'000'000;

// A recorded pause longer than this (say a recorder left running over a
// night, or a forged receive time 9e18 ns after the last) is replayed as
// this long, and said: a replay never sleeps for what it cannot mean.
inline constexpr int64_t kMaxReplayGapNs = 60'000'000'000;

struct ReplayDef {
  std::string file;
  uint32_t domain = 0;        // named in the closing line
  double rate = 1.0;          // x the recorded pace; 0: at once
  double wait_readers = 5.0;  // s to wait for a reader of any recorded topic
  int64_t patience_ns = kReplayPatienceNs;
};

// Makes the sink for the recording's topics; may throw (a DDS failure).
using SinkFactory = std::function<std::unique_ptr<SampleSink>(const std::vector<std::string>& topics)>;

// Opens def.file, checks its header's topics against `known` (the swarm's),
// makes the sink, waits for a reader, writes every sample (its waits in
// slices of at most 100 ms, each ending at a stop request), and says on
// `err` what it replayed. Exit status: 0 every sample written; 1 a sample
// not written, a file that breaks off, or a sink that failed; 2 a file
// that is no recording or names a topic not in `known` (no sink is made).
int replay(const ReplayDef& def, const std::vector<std::string>& known, const SinkFactory& make_sink,
           LoopClock& clock, const std::atomic<bool>& stop, std::ostream& err);

}  // namespace swarm::inspect
