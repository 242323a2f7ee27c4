#pragma once
// Wire samples built by hand for the codec tests (tests/dds/wire_*_test.cc):
// plain C structs of the generated swarm_dds.h, no DDS domain involved.

#include <cstdint>
#include <type_traits>
#include <vector>

namespace swarm::dds::testing {

// Points a Cyclone sequence at a vector the test owns (and keeps alive).
template <class Seq, class T>
void point_at(Seq& seq, std::vector<T>& v) {
  seq._maximum = static_cast<uint32_t>(v.size());
  seq._length = static_cast<uint32_t>(v.size());
  seq._buffer = v.data();
  seq._release = false;
}

// A sequence's contents, to compare with EXPECT_EQ.
template <class Seq>
auto values_of(const Seq& seq) {
  using T = std::remove_cv_t<std::remove_pointer_t<decltype(seq._buffer)>>;
  return std::vector<T>(seq._buffer, seq._buffer + seq._length);
}

}  // namespace swarm::dds::testing
