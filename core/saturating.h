#pragma once
// Sums of counters that other processes send: a forged or corrupt counter
// near 2^64 must not wrap a total into a small number (issue 33: a summary
// once held 18446744073709551612 from four robots' stats). A saturated sum
// stays at UINT64_MAX, which no honest run reaches.

#include <cstdint>

namespace swarm {

inline uint64_t saturating_add(uint64_t a, uint64_t b) { return b > UINT64_MAX - a ? UINT64_MAX : a + b; }

// a += b, saturating.
inline void add_to(uint64_t& a, uint64_t b) { a = saturating_add(a, b); }

}  // namespace swarm
