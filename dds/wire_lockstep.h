#pragma once
// LockstepWindow <-> swarm_dds_LockstepWindow (topic swarm_lockstep,
// world -> monitor and swarm_inspect). The wire splits the window's
// (robot, ticks it came last) pairs into two parallel sequences.

#include <cstdint>
#include <string>
#include <vector>

#include "core/messages.h"
#include "swarm_dds.h"

namespace swarm::dds {

// The encoder fills `msg`, whose sequences point into the vectors beside it.
struct WireLockstep {
  swarm_dds_LockstepWindow msg{};
  std::vector<uint64_t> histogram, last_count;
  std::vector<uint32_t> last_robot;
};
void to_wire(const LockstepWindow& w, WireLockstep* out);
// Refuses a window whose histogram has not LockstepWindow::kBuckets
// buckets, whose slowest-robot lists differ in length or are longer than
// `robots`, whose presence is not min <= max <= its robots, or that names
// a robot not below `robots`.
std::string from_wire(const swarm_dds_LockstepWindow& in, uint32_t robots, LockstepWindow* out);

}  // namespace swarm::dds
