#pragma once
// An id claimed by a lock a process holds for as long as it lives: robots
// started alike (compose replicas under DDS Security, each of which must
// present a certificate of its own, robot-<id>) take distinct ids without
// asking anyone. The lock is flock(2) on `dir`/.id-<k>.claim, so a robot
// that dies, however it dies, frees its id for the one started after it.

#include <cstdint>
#include <string>

namespace swarm::util {

// Claims *id if it is in [0, ids), else the lowest id there that no live
// process holds in `dir` (made if missing), into *id; "" on success, else
// why not (naming `dir`). The claim lasts until this process exits.
std::string claim_id(const std::string& dir, uint32_t ids, uint32_t* id);

}  // namespace swarm::util
