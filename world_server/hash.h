#pragma once
// FNV-1a (64 bit) over raw bytes: cheap, stable, and good enough to tell
// two states apart in determinism tests (Box2D's determinism test habit).

#include <cstdint>
#include <cstring>
#include <type_traits>

namespace swarm::world::detail {

class Fnv1a {
 public:
  template <typename T>
  void add(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &v, sizeof(T));
    for (unsigned char b : bytes) {
      h_ ^= b;
      h_ *= 0x100000001b3ull;
    }
  }
  uint64_t value() const { return h_; }

 private:
  uint64_t h_ = 0xcbf29ce484222325ull;
};

}  // namespace swarm::world::detail
