#pragma once
// The headless drawing of a scene (view/scene.h) with cairo: an image of
// W x H pixels, the arena above and a footer strip below it with the
// caption (left) and the legend (right). No X server, no browser.

#include <cstdint>
#include <string>

#include "view/colour.h"
#include "view/scene.h"
#include "view/transform.h"

typedef struct _cairo_surface cairo_surface_t;
typedef struct _cairo cairo_t;

namespace swarm::view {

class Canvas {
 public:
  // REQUIRES: width, height >= 64.
  Canvas(int width, int height);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  // Clears the picture and draws `scene`; afterwards transform() maps the
  // scene's world units to this picture's pixels.
  void paint(const Scene& scene);
  const Transform& transform() const { return transform_; }

  int width() const { return width_; }
  int height() const { return height_; }
  // Rows of width * 4 bytes, B G R A (what ffmpeg calls bgra).
  const uint8_t* pixels();
  int stride() const;
  Rgb pixel(int x, int y);
  // "" or why not.
  std::string write_png(const std::string& path);

 private:
  int width_, height_;
  cairo_surface_t* surface_;
  cairo_t* cr_;
  Transform transform_;
};

// The footer's height for a scene with `lines` caption lines.
int footer_height(size_t lines);

}  // namespace swarm::view
