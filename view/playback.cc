#include "view/playback.h"

#include <algorithm>
#include <cmath>

namespace swarm::view {

void Playback::play() {
  // Play at the end starts again from the first frame, as players do.
  if (index() + 1 >= frames_) position_ = 0;
  playing_ = true;
}

void Playback::step(long by) {
  playing_ = false;
  const long to = std::clamp(long(index()) + by, 0L, long(frames_) - 1);
  position_ = double(to);
}

void Playback::seek(size_t index) { position_ = double(std::min(index, frames_ - 1)); }

bool Playback::set_speed(double speed) {
  if (!(speed >= kMinSpeed && speed <= kMaxSpeed)) return false;
  speed_ = speed;
  return true;
}

bool Playback::advance(double seconds) {
  if (!playing_ || !(seconds > 0)) return false;
  const size_t before = index();
  const double last = double(frames_ - 1);
  position_ = std::min(last, position_ + seconds * speed_ * kFramesPerSecond);
  if (position_ >= last) playing_ = false;
  return index() != before;
}

}  // namespace swarm::view
