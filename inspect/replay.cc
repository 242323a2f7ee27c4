#include "inspect/replay.h"

#include <algorithm>
#include <cmath>

#include "inspect/command.h"
#include "inspect/print.h"
#include "inspect/recording.h"

namespace swarm::inspect {
namespace {

constexpr int64_t kReaderPollNs = 20'000'000;  // discovery is polled, not waited on
constexpr int64_t kAckWaitNs = 2'000'000'000;
constexpr int64_t kSleepSliceNs = 100'000'000;  // how soon a stop request ends a wait

// "" or why the recording cannot be replayed at all.
std::string open_recording(const std::string& file, const std::vector<std::string>& known, RecordReader* reader,
                           std::vector<std::string>* topics) {
  if (auto why = reader->open(file); !why.empty()) return why;
  topics->assign(reader->header().topics().begin(), reader->header().topics().end());
  for (const auto& t : *topics) {
    if (std::find(known.begin(), known.end(), t) == known.end()) {
      return file + ": unknown topic '" + t + "' in its header";
    }
  }
  return "";
}

int replay_to(const ReplayDef& def, RecordReader& reader, const std::vector<std::string>& topics, SampleSink& out,
              LoopClock& clock, const std::atomic<bool>& stop, std::ostream& err) {
  const auto stopped = [&] { return stop.load(std::memory_order_relaxed); };
  const auto since = [&](int64_t t) { return static_cast<double>(clock.steady_ns() - t) / 1e9; };
  // Someone to replay to: a reader of any recorded topic (bounded).
  const int64_t w0 = clock.steady_ns();
  const auto any_reader = [&] {
    return std::any_of(topics.begin(), topics.end(), [&](const std::string& t) { return out.matched(t) > 0; });
  };
  while (!stopped() && !any_reader() && since(w0) < def.wait_readers) clock.sleep_ns(kReaderPollNs);
  const int64_t t0 = clock.steady_ns();
  // The recording's time since its first sample, pauses longer than
  // kMaxReplayGapNs shortened to it (and a receive time earlier than the
  // one before taken as no pause).
  bool started = false;
  int64_t previous = 0, timeline_ns = 0;
  uint64_t n = 0, failed = 0, gaps = 0;  // samples written, and not; pauses shortened
  // Sleeps `wait_s` in slices, each ending at a stop request: false if stopped.
  const auto pace = [&](double wait_s) {
    for (int64_t left = std::llround(wait_s * 1e9); left > 0 && !stopped(); left -= kSleepSliceNs) {
      clock.sleep_ns(std::min(left, kSleepSliceNs));
    }
    return !stopped();
  };
  proto::RecordedSample s;
  std::string why;
  while (!stopped() && reader.next(&s, &why)) {
    const int64_t at = s.received_ns();
    if (!started) previous = at, started = true;
    // Unsigned: the difference of two int64 receive times may not fit one.
    const uint64_t gap = at > previous ? static_cast<uint64_t>(at) - static_cast<uint64_t>(previous) : 0;
    if (gap > static_cast<uint64_t>(kMaxReplayGapNs)) {
      if (gaps++ == 0) {
        err << "swarm_inspect: " << def.file << ": sample " << n + failed + 1 << " was received "
            << num("%.3g", static_cast<double>(gap) / 1e9) << " s after the one before; replayed "
            << kMaxReplayGapNs / 1'000'000'000 << " s after it (and any more such)\n";
      }
    }
    timeline_ns += static_cast<int64_t>(std::min(gap, static_cast<uint64_t>(kMaxReplayGapNs)));
    previous = at;
    if (!pace(replay_wait(0, timeline_ns, def.rate, since(t0)))) break;  // the pace asked for
    if (auto e = out.write(s.topic(), s.cdr(), def.patience_ns); !e.empty()) {
      err << "swarm_inspect: " << def.file << ": sample " << n + failed + 1 << ": " << e << "\n";
      ++failed;
    } else {
      ++n;
    }
  }
  out.wait_for_acks(kAckWaitNs);
  if (!why.empty()) err << "swarm_inspect: " << why << " (replayed the " << n << " before it)\n";
  err << "swarm_inspect: replayed " << n << " samples from " << def.file << " onto domain " << def.domain
      << " in " << num("%.1f", since(t0)) << " s";
  if (failed > 0) err << "; " << failed << " not written";
  if (gaps > 0) err << "; " << gaps << " pauses longer than " << kMaxReplayGapNs / 1'000'000'000 << " s shortened";
  err << "\n";
  return why.empty() && failed == 0 ? 0 : 1;
}

}  // namespace

int replay(const ReplayDef& def, const std::vector<std::string>& known, const SinkFactory& make_sink,
           LoopClock& clock, const std::atomic<bool>& stop, std::ostream& err) {
  RecordReader reader;
  std::vector<std::string> topics;
  if (auto why = open_recording(def.file, known, &reader, &topics); !why.empty()) {
    err << "swarm_inspect: " << why << "\n";
    return 2;
  }
  try {
    const std::unique_ptr<SampleSink> out = make_sink(topics);
    return replay_to(def, reader, topics, *out, clock, stop, err);
  } catch (const std::exception& e) {
    err << "swarm_inspect: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace swarm::inspect
