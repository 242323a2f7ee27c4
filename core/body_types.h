#pragma once
// What travels on the "body" channel between the world and a robot's mind
// (docs/design.md, "What runs"): 11 sensor values one way, two wheel speeds the other.
// Plain structs; the DDS edge converts them to and from its wire types.

#include <array>
#include <cstdint>

namespace swarm {

// Sensor layout (docs/design.md, "The robot and the world"). Ray angles relative to the heading, counter-
// clockwise positive: -90, -45, 0, +45, +90 degrees. Each value in [0,1]:
// 0 = object at minimum distance (touching), 1 = at range or nothing.
inline constexpr int kRayCount = 5;
inline constexpr int kProximityFirst = 0;   // 0..4: walls and robots
inline constexpr int kPlantRayFirst = 5;    // 5..9: plants only
inline constexpr int kSmell = 10;           // nearest plant, any direction
inline constexpr int kSensorCount = 11;
inline constexpr std::array<double, kRayCount> kRayAnglesDeg = {-90.0, -45.0, 0.0, 45.0, 90.0};

using Sensors = std::array<float, kSensorCount>;

// Wheel speeds in world units per tick, each in [-max_speed, +max_speed].
struct Motor {
  float left = 0.0f;
  float right = 0.0f;
  friend bool operator==(const Motor&, const Motor&) = default;
};

}  // namespace swarm
