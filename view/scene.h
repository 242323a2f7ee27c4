#pragma once
// The drawing of one view as a list of shapes in world units, in the order
// they are painted: what the headless render (view/canvas.h) draws,
// and what the page is to draw, so that they agree by construction.
// Layers: arena, plants, gossip, trails, the selected robot's rays, robots
// with their heading marks, the selection ring. The legend and the caption
// lines are painted over it in pixels.

#include <cstdint>
#include <string>
#include <vector>

#include "core/arena_view.h"
#include "view/colour.h"
#include "view/trails.h"

namespace swarm::view {

struct Style {
  Rgb fill, stroke;
  bool filled = false, stroked = false;
  float line_px = 1;  // stroke width, pixels
  float alpha = 1;
  bool dashed = false;
};

struct Item {
  enum class Kind : uint8_t { kRect, kLine, kDisc, kPath };
  Kind kind = Kind::kDisc;
  // rect: x0 y0 x1 y1; line: ax ay bx by; disc: cx cy; path: x y per point.
  std::vector<float> xy;
  float radius = 0;  // disc, world units
  Style style;
  int robot = -1;  // the robot this item draws (its disc), for picking
};

// Who sent gossip to whom (robot ids) lately, and how much.
struct Link {
  uint32_t from = 0, to = 0;
  uint64_t messages = 0;
};

struct SceneDef {
  ColourScale scale;
  int selected = -1;  // a robot whose sensors are drawn, or -1
  bool trails = true, gossip = true;
};

struct Scene {
  float width = 0, height = 0;  // the arena's
  std::vector<Item> items;
  Legend legend;
  std::vector<std::string> caption;  // tick and season, then the selected robot's numbers
};

// `trails` may be null (none drawn).
Scene make_scene(const ArenaView& v, const SceneDef& def, const Trails* trails, const std::vector<Link>& links);

}  // namespace swarm::view
