#pragma once
// The arena as a watcher sees it (swarm_view, the one-process run's view
// file, swarm_inspect): the world's part, a few times a second on the
// swarm_view topic (world_server/world_view.h builds it), and what only a
// robot knows, with its stats (RobotStats::mind). Plain structs; the DDS
// edge and the view file convert them.

#include <array>
#include <cstdint>
#include <vector>

namespace swarm {

// The arena's fixed part: enough to draw it and a robot's rays.
struct ArenaShape {
  float width = 0, height = 0;
  std::vector<std::array<float, 4>> boxes;  // x0, y0, x1, y1 (solid)
  std::vector<std::array<float, 4>> walls;  // ax, ay, bx, by (thin)
  float robot_diameter = 0, plant_radius = 0;
  float proximity_range = 0, plant_ray_range = 0, smell_range = 0;  // from the body's surface
  friend bool operator==(const ArenaShape&, const ArenaShape&) = default;
};

// One robot's body as the world has it.
struct BodyInView {
  float x = 0, y = 0, heading = 0;  // world units; radians, counter-clockwise from +x
  float left = 0, right = 0;        // the wheel speeds of the last step, as applied (clamped)
  bool collided = false;            // collided in the last step
  uint64_t collisions = 0;          // since the start
  uint64_t plants_eaten = 0;        // since the start
  friend bool operator==(const BodyInView&, const BodyInView&) = default;
};

// What only the robot knows, for colouring it and for its panel.
struct MindInView {
  uint32_t tau = 0;                // of the genome being evaluated
  uint32_t evaluation_ticks = 0;   // world steps of that evaluation so far
  uint32_t evaluation_plants = 0;  // plants eaten in them
  double fitness = 0;              // of the robot's last completed evaluation (paper §4)
  double sigma = 0;                // geometric mean of the genome's step sizes
  uint64_t genome_id = 0;
  uint64_t lineage = 0;            // the genome's root ancestor by first parents
  friend bool operator==(const MindInView&, const MindInView&) = default;
};

struct ArenaView {
  uint64_t tick = 0;
  int season = 1;
  ArenaShape shape;
  std::vector<BodyInView> bodies;               // by robot id
  std::vector<std::array<float, 2>> plants;     // centres: an eaten plant is redrawn at once
  std::vector<MindInView> minds;                // by robot id; empty over DDS (the robots' stats have them)
  friend bool operator==(const ArenaView&, const ArenaView&) = default;
};

}  // namespace swarm
