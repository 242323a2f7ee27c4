#pragma once
// swarm_view render: a run's view file drawn headless (view/canvas.h) into
// one PNG (the frame of --tick, default the last) or an mp4 of a tick
// range (view/video.h), with trails and the chosen colouring.

#include <cstdint>
#include <iosfwd>
#include <limits>
#include <string>

#include "view/colour.h"

namespace swarm::view {

struct RenderDef {
  std::string source;  // a run folder, or its view.pb(.zst)
  std::string png, mp4;
  static constexpr uint64_t kLast = std::numeric_limits<uint64_t>::max();
  uint64_t tick = kLast;           // --png: the frame at this tick (or the last before it)
  uint64_t from = 0, to = kLast;   // --mp4: the ticks drawn
  int fps = 30;
  // File frames per video frame: 1 shows every frame of the file, 4 every
  // fourth, 0.25 each frame four times.
  double speed = 1;
  int width = 1280, height = 720;
  ColourBy colour_by = ColourBy::kTau;
  uint64_t trail_ticks = 2000;  // 0: no trails
  int selected = -1;            // a robot whose sensors are drawn
  bool quiet = false;
};

// Returns the program's exit status: 0, 1 (the render failed: an unreadable
// file, ffmpeg), 2 (a request the file cannot meet). Progress and errors on
// `err`, what was written on `out`.
int render(const RenderDef& def, std::ostream& out, std::ostream& err);

// swarm_view behaviour: view/behaviour.h's table of the file at `source`.
// Exit status 0, or 1 (the file is unreadable).
int behaviour(const std::string& source, uint64_t window_ticks, std::ostream& out, std::ostream& err);

}  // namespace swarm::view
