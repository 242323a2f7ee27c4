#include "dds/wire_frame.h"

#include "dds/wire_sequence.h"

namespace swarm::dds {

void to_wire(const Frame& f, WireFrame* out) {
  const size_t n = f.sensors.size();
  out->sensors.resize(n * kSensorCount);
  for (size_t i = 0; i < n; ++i) {
    for (int k = 0; k < kSensorCount; ++k) out->sensors[i * kSensorCount + k] = f.sensors[i][k];
  }
  out->plants.assign(f.plants_eaten.begin(), f.plants_eaten.end());
  out->msg.tick = f.tick;
  out->msg.season = f.season;
  out->msg.robots = static_cast<uint32_t>(n);
  detail::point(out->msg.sensors, out->sensors);
  detail::point(out->msg.plants_eaten, out->plants);
}

std::string from_wire(const swarm_dds_Frame& in, uint32_t expected_robots, Frame* out,
                      uint32_t only, int32_t max_plants) {
  if (in.robots != expected_robots) {
    return "frame for " + std::to_string(in.robots) + " robots, expected " +
           std::to_string(expected_robots);
  }
  if (in.sensors._length != in.robots * kSensorCount || in.plants_eaten._length != in.robots) {
    return "frame arrays do not match its robot count";
  }
  if (in.season < 1 || in.season > 3) return "frame season " + std::to_string(in.season);
  if (only != kAllSlots && only >= in.robots) return "frame has no slot for robot " + std::to_string(only);
  out->tick = in.tick;
  out->season = in.season;
  out->sensors.resize(in.robots);
  out->plants_eaten.resize(in.robots);
  const uint32_t first = only == kAllSlots ? 0 : only;
  const uint32_t last = only == kAllSlots ? in.robots : only + 1;
  for (uint32_t i = first; i < last; ++i) {
    for (int k = 0; k < kSensorCount; ++k) {
      const float v = in.sensors._buffer[i * kSensorCount + k];
      if (!(v >= 0.0f && v <= 1.0f)) return "sensor value outside [0,1] or NaN";
      out->sensors[i][k] = v;
    }
    const int32_t e = in.plants_eaten._buffer[i];
    if (e < 0 || e > max_plants) {
      return "robot " + std::to_string(i) + " ate " + std::to_string(e) + " plants in one tick, outside [0, " +
             std::to_string(max_plants) + "]";
    }
    out->plants_eaten[i] = e;
  }
  return "";
}

}  // namespace swarm::dds
