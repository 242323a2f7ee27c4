#pragma once
// Plain C++ messages <-> the DDS wire types of idl/swarm_dds.idl. Only the
// DDS edge uses this. Decoding a received sample is where untrusted data
// enters: each from_wire checks shapes and ranges and returns "" or the
// reason the sample is dropped (the caller counts and logs it).

#include <string>

#include "core/gossip.h"
#include "core/messages.h"
#include "swarm_dds.h"

namespace swarm::dds {

// Encoders fill `out`, whose sequences point into `storage`-like members of
// the Wire* holders below, so no dds_alloc/free is needed for writing.
struct WireFrame {
  swarm_dds_Frame msg{};
  std::vector<float> sensors;
  std::vector<int32_t> plants;
};
void to_wire(const Frame& f, WireFrame* out);
// `only`: a robot reads its own slot of the frame only, so only that slot is
// checked and copied (the shape is checked whole); the other slots of `out`
// keep what they held. kAllSlots: every slot.
constexpr uint32_t kAllSlots = 0xFFFFFFFFu;
std::string from_wire(const swarm_dds_Frame& in, uint32_t expected_robots, Frame* out,
                      uint32_t only = kAllSlots);

void to_wire(const MotorCommand& m, swarm_dds_Motor* out);
std::string from_wire(const swarm_dds_Motor& in, MotorCommand* out);

void to_wire(const EvaluationReport& r, swarm_dds_EvaluationReport* out);
std::string from_wire(const swarm_dds_EvaluationReport& in, uint32_t robots, EvaluationReport* out);

void to_wire(const WorldStatus& s, swarm_dds_WorldStatus* out);
std::string from_wire(const swarm_dds_WorldStatus& in, WorldStatus* out);

struct WireLockstep {
  swarm_dds_LockstepWindow msg{};
  std::vector<uint64_t> histogram, last_count;
  std::vector<uint32_t> last_robot;
};
void to_wire(const LockstepWindow& w, WireLockstep* out);
std::string from_wire(const swarm_dds_LockstepWindow& in, uint32_t robots, LockstepWindow* out);

struct WireRobotStats {
  swarm_dds_RobotStats msg{};
  std::vector<swarm_dds_Link> links;
  std::vector<swarm_dds_Count> rejected;
};
void to_wire(const RobotStats& r, WireRobotStats* out);
std::string from_wire(const swarm_dds_RobotStats& in, uint32_t robots, RobotStats* out);

struct WireGossip {
  swarm_dds_Gossip msg{};
  std::vector<swarm_dds_CacheItem> items;
  std::vector<swarm_dds_Genome> genomes;
};
void to_wire(const GossipMessage& m, WireGossip* out);
// Limits guard against samples that would make us allocate absurdly; the
// newscast validates the content (genes, fitness, ids) afterwards.
struct GossipLimits {
  uint32_t max_items = 64;
  uint32_t max_population = 16;
  uint32_t max_genes = 1024;
};
std::string from_wire(const swarm_dds_Gossip& in, const GossipLimits& lim, GossipMessage* out);

}  // namespace swarm::dds
