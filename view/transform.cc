#include "view/transform.h"

#include <algorithm>

namespace swarm::view {

Transform::Transform(double arena_width, double arena_height, int width_px, int height_px, double margin_px)
    : width_(width_px), height_(height_px) {
  const double room_x = std::max(1.0, width_px - 2 * margin_px), room_y = std::max(1.0, height_px - 2 * margin_px);
  scale_ = std::min(room_x / arena_width, room_y / arena_height);
  ox_ = (width_px - arena_width * scale_) / 2;
  // World y = 0 at the picture's bottom edge of the arena.
  oy_ = (height_px + arena_height * scale_) / 2;
}

}  // namespace swarm::view
