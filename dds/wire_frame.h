#pragma once
// Frame <-> swarm_dds_Frame (topic swarm_frame, world -> robots). The wire
// holds the sensors flat, robot-major (robots * kSensorCount values).

#include <cstdint>
#include <string>
#include <vector>

#include "core/messages.h"
#include "swarm_dds.h"

namespace swarm::dds {

// The encoder fills `msg`, whose sequences point into the vectors beside
// it, so no dds_alloc/free is needed for writing.
struct WireFrame {
  swarm_dds_Frame msg{};
  std::vector<float> sensors;
  std::vector<int32_t> plants;
};
void to_wire(const Frame& f, WireFrame* out);

// Refuses a frame for another robot count, with arrays that do not match
// it, a season outside 1-3, a sensor outside [0, 1] or NaN, or plants eaten
// in the tick outside [0, max_plants] (the most the arena holds: the
// run's PlantDef::most()). `only`: a robot reads its own slot of the frame
// only, so only that slot is checked and copied (the shape is checked
// whole); the other slots of `out` keep what they held. kAllSlots: every
// slot.
constexpr uint32_t kAllSlots = 0xFFFFFFFFu;
constexpr int32_t kMaxPlantsEaten = 1000;
std::string from_wire(const swarm_dds_Frame& in, uint32_t expected_robots, Frame* out,
                      uint32_t only = kAllSlots, int32_t max_plants = kMaxPlantsEaten);

}  // namespace swarm::dds
