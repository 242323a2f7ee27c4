#pragma once
// Internal to the wire codecs (dds/wire_*.cc): a Cyclone sequence pointed
// at memory we own, for writing. `_release = false` tells Cyclone the buffer
// is not its to free; dds_write serialises before returning, so the vector
// only has to outlive the write.

#include <cstdint>
#include <vector>

namespace swarm::dds::detail {

template <class Seq, class T>
void point(Seq& seq, std::vector<T>& v) {
  seq._maximum = static_cast<uint32_t>(v.size());
  seq._length = static_cast<uint32_t>(v.size());
  seq._buffer = v.data();
  seq._release = false;
}

// The same over memory a plain message holds, which the wire type's
// non-const pointer would otherwise not accept: the writer only reads it.
template <class Seq, class T>
void borrow(Seq& seq, const std::vector<T>& v) {
  seq._maximum = static_cast<uint32_t>(v.size());
  seq._length = static_cast<uint32_t>(v.size());
  seq._buffer = const_cast<T*>(v.data());
  seq._release = false;
}

}  // namespace swarm::dds::detail
