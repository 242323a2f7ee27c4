#pragma once
// Where a replay is and how it moves: play, pause, step, a speed of 0.25x
// to 64x, seek. 1x shows kFramesPerSecond frames a second (a live swarm's
// view topic rate, world_server --view-hz), whatever the file's ticks
// between frames; time is handed in, so that tests need no clock.

#include <cstddef>
#include <cstdint>

namespace swarm::view {

class Playback {
 public:
  static constexpr double kFramesPerSecond = 10;
  static constexpr double kMinSpeed = 0.25, kMaxSpeed = 64;

  // REQUIRES: frames > 0. Starts at the first frame, playing.
  explicit Playback(size_t frames) : frames_(frames) {}

  void play();
  void pause() { playing_ = false; }
  // `by` frames on (or back), paused, clamped to the file.
  void step(long by);
  void seek(size_t index);
  // False (and no change) outside [kMinSpeed, kMaxSpeed].
  bool set_speed(double speed);
  // Moves on by `seconds` of wall time while playing; at the last frame it
  // pauses. True if the frame shown changed.
  bool advance(double seconds);

  size_t index() const { return size_t(position_); }
  bool playing() const { return playing_; }
  double speed() const { return speed_; }
  size_t frames() const { return frames_; }

 private:
  size_t frames_;
  double position_ = 0;  // in frames; its whole part is shown
  double speed_ = 1;
  bool playing_ = true;
};

}  // namespace swarm::view
