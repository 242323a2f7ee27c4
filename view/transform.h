#pragma once
// World units to pixels: the arena fitted into a picture of W x H pixels
// with a margin, its aspect kept, centred, y up in the world and down in
// the picture (the world's angles are counter-clockwise, as drawn).

namespace swarm::view {

struct Pixel {
  double x = 0, y = 0;
};

class Transform {
 public:
  Transform() = default;
  // REQUIRES: arena and picture sizes > 0.
  Transform(double arena_width, double arena_height, int width_px, int height_px, double margin_px = 8);

  Pixel to_pixel(double x, double y) const { return {ox_ + x * scale_, oy_ - y * scale_}; }
  // The inverse, for picking a robot under the mouse.
  void to_world(Pixel p, double* x, double* y) const {
    *x = (p.x - ox_) / scale_;
    *y = (oy_ - p.y) / scale_;
  }
  double scale() const { return scale_; }  // pixels per world unit
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  double scale_ = 1, ox_ = 0, oy_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace swarm::view
