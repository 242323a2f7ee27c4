#pragma once
// The paper's behavioural claims (§4.1: "finding plants by smell, patch
// exploitation, wall following", "always driving forwards", "avoiding
// collisions with other robots") measured from a view file's frames, per
// window of consecutive frames (a view span, or a season within it):
//  - forward: the share of robot-frames whose mean applied wheel speed is
//    above zero;
//  - collisions and plants per robot-tick: from the bodies' counters, so
//    exact however far apart the frames;
//  - wall distance: the mean distance from a robot's centre to the nearest
//    interior wall or box edge, and near walls: the share of robot-frames
//    within kNearWallDiameters diameters of one (wall following);
//  - near plants: the share of robot-frames with a plant centre within
//    kNearPlantDiameters robot diameters (season 2's patches are 32 units
//    across, so inside one this holds);
//  - smell alignment: the mean cosine between the heading and the direction
//    to the plant its smell measures, over robot-frames that smell one (0
//    for headings that ignore it, 1 for driving straight at it).

#include <cstdint>
#include <iosfwd>
#include <vector>

#include "core/arena_view.h"

namespace swarm::view {

inline constexpr double kNearPlantDiameters = 4;
inline constexpr double kNearWallDiameters = 2;  // season 3's plants grow within 18 units of walls

struct BehaviourWindow {
  uint64_t first_tick = 0, last_tick = 0;
  int season = 0;
  uint64_t frames = 0, robot_frames = 0;
  uint64_t counted_ticks = 0;  // the ticks the counters' rates are over
  double forward = 0;
  double collisions_per_robot_tick = 0, plants_per_robot_tick = 0;
  double wall_distance = 0, near_walls = 0;
  double near_plants = 0;
  double smell_alignment = 0;
  uint64_t smelling_frames = 0;  // the robot-frames smell_alignment is over
};

class BehaviourMeter {
 public:
  // `every`: the file's ticks between frames; a larger step between two
  // frames, or another season, starts a new window, and so does a window
  // `window_ticks` long (0: no limit; its rates then start where the last
  // one's ended).
  explicit BehaviourMeter(uint64_t every, uint64_t window_ticks = 0) : every_(every), window_ticks_(window_ticks) {}
  void add(const ArenaView& v);
  // Every window so far, the last one included.
  std::vector<BehaviourWindow> windows() const;

 private:
  struct Sums {
    BehaviourWindow w;
    double forward = 0, wall = 0, near_wall = 0, near = 0, align = 0;
    ArenaView first, last;  // for the counters
  };
  static BehaviourWindow finish(const Sums& s);
  uint64_t every_, window_ticks_;
  std::vector<Sums> done_;
  Sums open_;
  bool have_ = false;
};

// The windows as a table for people.
void print_behaviour(const std::vector<BehaviourWindow>& ws, std::ostream& out);

}  // namespace swarm::view
