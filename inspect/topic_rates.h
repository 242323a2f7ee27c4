#pragma once
// `swarm_inspect hz` and `bw`: every topic at once. Per topic the samples
// seen, their rate, the spread of the intervals between them (min, max,
// standard deviation), bytes per second and the mean and largest sample.
// A topic may be read in bursts (a reader for part of each period, so
// that the inspector does not cost the swarm every sample of a per-tick
// topic): its rate is then 1 / the mean interval within bursts, and its
// bytes per second that rate times the mean size.
// Pure: (topic, time, size) in, rows out.

#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace swarm::inspect {

struct TopicRate {
  std::string topic;
  uint64_t samples = 0;
  double rate_hz = 0.0;      // samples / watched seconds
  double interval_min_ms = 0.0, interval_max_ms = 0.0, interval_std_ms = 0.0;
  double bytes_per_s = 0.0;
  double size_mean = 0.0;
  uint64_t size_max = 0;
  bool sampled = false;  // read in bursts
  uint64_t bursts = 0;   // bursts that brought a sample
};

// When a burst is on: the first `burst_s` seconds of every `period_s`.
struct Bursts {
  double burst_s = 1.0, period_s = 10.0;
  bool on(double t_s) const { return burst_s >= period_s || std::fmod(t_s, period_s) < burst_s; }
};

class TopicRates {
 public:
  // `start_s`: when the watch began (rates are over [start, now]).
  explicit TopicRates(double start_s) : start_(start_s) {}
  void on_sample(const std::string& topic, double t_s, uint64_t bytes);
  // `topic` is read in bursts; pause() when one ends: the next sample
  // starts a new one, with no interval across the gap.
  void set_sampled(const std::string& topic) { acc_[topic].sampled = true; }
  void pause(const std::string& topic) { acc_[topic].paused = true; }
  // `topics`: rows for these in this order (zero rows for silent ones),
  // then any other topic seen.
  std::vector<TopicRate> rows(double now_s, const std::vector<std::string>& topics) const;

 private:
  struct Acc {
    uint64_t n = 0, bytes = 0, size_max = 0;
    bool sampled = false, paused = true;  // paused: the next sample opens a burst
    uint64_t bursts = 0;
    double last = 0.0;
    uint64_t intervals = 0;
    double sum = 0.0, sum2 = 0.0, min = 0.0, max = 0.0;  // of intervals, s
  };
  double start_;
  std::map<std::string, Acc> acc_;
};

}  // namespace swarm::inspect
