#pragma once
// How many fields an aggregate has, counted by the compiler (C++20): the
// most initialisers `T{...}` accepts when each one converts to any type.
// The codec tests static_assert each message's count beside the code that
// fills every field, so a field added to a message (or to a wire type) stops
// the build until the test fills it, and then the round trips fail for
// every codec that forgets it.
//
// Each initialiser converts straight to its field's type, so a field that is
// itself an aggregate (Motor in MotorCommand) counts once: brace elision only
// applies to an initialiser that cannot convert. Static members, member
// functions and default member initialisers do not count.

#include <cstddef>
#include <utility>
#include <vector>

namespace swarm::test {

template <std::size_t>
struct AnyField {
  // Declared only: used in unevaluated contexts.
  template <class T>
  constexpr operator T() const;  // NOLINT: implicit on purpose
};

template <class T, std::size_t... I>
constexpr bool initializable_with(std::index_sequence<I...>) {
  return requires { T{AnyField<I>{}...}; };
}

template <class T, std::size_t N = 0>
constexpr std::size_t field_count() {
  if constexpr (initializable_with<T>(std::make_index_sequence<N + 1>{})) {
    return field_count<T, N + 1>();
  } else {
    return N;
  }
}

// The counter itself: a nested aggregate and a container count once, a
// static member not at all.
namespace field_count_check {
struct Inner {
  int a = 1;
  float b = 2;
};
struct Outer {
  static constexpr int kIgnored = 3;
  Inner inner;
  std::vector<int> v;
  bool flag = false;
};
static_assert(field_count<Inner>() == 2);
static_assert(field_count<Outer>() == 3);
}  // namespace field_count_check

}  // namespace swarm::test

// "EvaluationReport has 17 fields" where the test fills them: when the
// struct grows, the build stops here and says what to do.
#define SWARM_EXPECT_FIELDS(T, N)                                              \
  static_assert(::swarm::test::field_count<T>() == (N),                        \
                #T " no longer has " #N " fields: fill the new one here, "     \
                "check it in the round-trip tests and carry it in every codec " \
                "(dds/dds_convert.h lists them), then update this count")
