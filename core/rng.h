#pragma once
// Deterministic random numbers, identical on every run and every machine.
//
// The standard library's distributions are implementation-defined, so we
// draw everything from our own: xoshiro256** (Blackman & Vigna) seeded with
// splitmix64, uniform doubles from the top 53 bits, normals by Box-Muller.
// Each purpose (plant placement, initial poses, one robot's evolution...)
// gets its own stream so that adding draws in one place never shifts another
// (the ARGoS habit). Streams are derived from (seed, stream id).

#include <array>
#include <cmath>
#include <cstdint>

namespace swarm {

class Rng {
 public:
  using State = std::array<uint64_t, 4>;

  // Well-known stream ids; robots use kRobotStreamBase + robot id.
  static constexpr uint64_t kPlantStream = 1;
  static constexpr uint64_t kPoseStream = 2;
  static constexpr uint64_t kRadioFaultStream = 3;
  static constexpr uint64_t kCrashStream = 4;
  static constexpr uint64_t kRobotStreamBase = 1000;

  explicit Rng(uint64_t seed = 0, uint64_t stream = 0) {
    uint64_t x = seed ^ (stream * 0xD1B54A32D192ED03ull);
    for (auto& w : s_) w = splitmix64(x);
  }

  uint64_t next() {
    const uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Uniform in [a, b).
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  // Uniform integer in [0, n). REQUIRES: n > 0. Lemire's multiply-shift.
  uint32_t below(uint32_t n) {
    return static_cast<uint32_t>(((next() >> 32) * static_cast<uint64_t>(n)) >> 32);
  }
  bool bernoulli(double p) { return uniform() < p; }
  // Standard normal by Box-Muller; one value per call so the state stays the
  // four words of xoshiro (no cached second value to snapshot).
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

  const State& state() const { return s_; }
  void set_state(const State& s) { s_ = s; }

 private:
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static uint64_t splitmix64(uint64_t& x) {
    uint64_t z = (x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  State s_{};
};

}  // namespace swarm
