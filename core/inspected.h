#pragma once
// What swarm_inspect sees of a live swarm (issue 15), as plain data: the
// participants and endpoints that discovery announced, and each sample
// decoded with the swarm's own checks. dds/dds_inspector.h fills these
// from Cyclone; inspect/ makes the views from them without DDS.

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "core/gossip.h"
#include "core/identity.h"
#include "core/messages.h"

namespace swarm {

struct ParticipantInfo {
  uint32_t domain = 0;
  std::string guid;
  bool swarm = false;  // its USER_DATA is a swarm identity
  Identity identity;
};

struct EndpointInfo {
  uint32_t domain = 0;
  bool writer = false;
  std::string guid, participant_guid;
  std::string topic, type;
  bool reliable = false;
  bool transient_local = false;
  bool keep_all = false;
  int32_t depth = 0;
  std::vector<std::string> partitions;
};

struct JoinSample {
  uint64_t nonce = 0;
  uint32_t robot_id = 0;
  bool ready = false;
};

// A gossip message with what the sending radio stamped on it.
struct GossipSample {
  GossipMessage msg;
  uint32_t incarnation = 0;
  uint64_t seq = 0;
  int64_t sent_ns = 0;
};

using Decoded = std::variant<std::monostate, Frame, MotorCommand, EvaluationReport, WorldStatus,
                             JoinSample, RobotStats, GossipSample, LockstepWindow, ArenaView>;

struct InspectedSample {
  std::string topic;
  int64_t source_ns = 0;    // the writer's clock
  int64_t received_ns = 0;  // ours, when taken
  uint32_t bytes = 0;       // serialized size
  uint64_t writer = 0;      // the writer's instance handle
  std::string why;          // non-empty: it failed the swarm's checks
  Decoded message;          // monostate when `why` is set
  std::string cdr;          // the serialized bytes, if InspectDef::keep_cdr
};

}  // namespace swarm
