#pragma once
// Joining the distributed swarm, the world's side. A robot process asks with
// a random nonce and either the id it was started with (--id) or kAnyId;
// first to claim an id (ready = false), then, once its radio and lockstep
// endpoints are matched, to be counted in (ready = true). The desk grants
// free ids, answers repeated asks the same way (a reply can be lost), and
// refuses an id that another robot holds: two processes answering as robot k
// would both steer body k. A robot restarted after a crash asks for its id
// again with a new nonce; the old holder is absent by then (it missed a
// deadline), so the id passes to the newcomer. Pure logic: the world server
// carries the asks and answers over DDS, the tests call it directly.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "world_server/world_node.h"

namespace swarm::world {

class JoinDesk {
 public:
  static constexpr uint32_t kAnyId = kAnyRobotId;

  struct Answer {
    uint32_t id = kAnyId;  // the id granted; kAnyId: refused (see why)
    bool joined = false;   // this ask made the robot present
    std::string why;       // why it was refused, for the log
  };

  // Robots become present in `node` (not owned) when they say ready.
  JoinDesk(WorldNode* node, uint32_t robots);

  // One ask. A nonce of 0 is refused (0 marks a free id here).
  Answer on_join(uint64_t nonce, uint32_t id, bool ready);

  // The nonce holding `id`, or 0 if none does.
  uint64_t holder(uint32_t id) const { return holders_[id]; }

 private:
  // May `nonce` take `id`? Empty if so, else why not.
  std::string refusal(uint32_t id, uint64_t nonce) const;

  WorldNode* node_;
  std::vector<uint64_t> holders_;       // by id; 0 = free
  std::vector<uint8_t> ever_present_;   // by id: its holder has been present
  std::map<uint64_t, Answer> grants_;   // by nonce: the first answer
};

}  // namespace swarm::world
