#pragma once
// What swarm_view's server and its page say to each other over the
// WebSocket, as JSON text (docs/view.md, "The page's protocol"): the
// server's hello, frames (view/scene.h's items, the legend, the caption,
// the robots), the series and the status; the page's commands. Pure: no
// sockets here.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/arena_view.h"
#include "view/colour.h"
#include "view/scene.h"
#include "view/series.h"

namespace swarm::view {

struct Hello {
  bool live = false;
  std::string source;  // the file, or "domain D"
  uint32_t domain = 0;
  float width = 0, height = 0;
  size_t robots = 0;
  uint64_t first_tick = 0, last_tick = 0, frames = 0, every = 0, stride = 1;
  ColourBy colour_by = ColourBy::kTau;
  uint64_t trail = 0;
  uint64_t window = 0;
};
std::string hello_json(const Hello& h);

// How one page wants the arena shown.
struct Show {
  ColourBy colour_by = ColourBy::kTau;
  uint64_t trail = 2000;  // ticks; 0: none
  int selected = -1;
  bool gossip = true;
};

struct FrameInfo {
  long index = -1;  // a replay's frame; -1 live
  bool playing = false;
  double speed = 1;
  bool has_behind = false;
  int64_t behind_ms = 0;
};
std::string frame_json(const ArenaView& v, const Scene& scene, const ColourScale& scale, const Show& show,
                       const FrameInfo& info);

// Points not `known` are left out.
std::string series_json(const std::vector<SeriesPoint>& points);

enum class Status { kWaiting, kLive, kEnded, kReplay, kError };
const char* status_name(Status s);
std::string status_json(Status s, const std::string& text);

struct Command {
  enum class Kind { kPlay, kPause, kStep, kSpeed, kSeek, kSelect, kColour, kTrail, kGossip };
  Kind kind = Kind::kPause;
  double number = 0;  // step's frames, speed, seek's tick, select's robot, trail's ticks
  ColourBy colour_by = ColourBy::kTau;
  bool on = false;
};
// "" and *out set, or why the text is not a command (the page is ours, but
// a socket takes anything).
std::string parse_command(std::string_view text, Command* out);

}  // namespace swarm::view
