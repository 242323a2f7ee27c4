#pragma once
// Stopping on request: SIGINT and SIGTERM set one flag that every program's
// loop polls between waits (a lock-free atomic is safe to set in a handler).
// The runner and the sweep take the flag by reference, so tests pass their own.

#include <atomic>

namespace swarm::util {

// Installs the handlers for SIGINT and SIGTERM (idempotent).
void install_stop_handlers();

// The flag the handlers set.
const std::atomic<bool>& stop_flag();

inline bool stop_requested() { return stop_flag().load(std::memory_order_relaxed); }

}  // namespace swarm::util
