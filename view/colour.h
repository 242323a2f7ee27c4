#pragma once
// How swarm_view colours robots (by tau, fitness, lineage or collision) and
// the rest of the arena, with the legend that explains a scale. One home for
// every colour, so that the page and the headless render agree.

#include <cstdint>
#include <string>
#include <vector>

#include "core/arena_view.h"

namespace swarm::view {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

// "#rrggbb".
std::string hex(Rgb c);

// The arena's own colours.
inline constexpr Rgb kBackground{250, 250, 246};
inline constexpr Rgb kBoundary{60, 60, 60};
inline constexpr Rgb kBox{160, 160, 156};
inline constexpr Rgb kWall{80, 80, 80};
inline constexpr Rgb kOutline{30, 30, 30};
inline constexpr Rgb kGossip{40, 110, 220};
inline constexpr Rgb kProximityRay{230, 120, 20};
inline constexpr Rgb kPlantRay{20, 150, 60};
inline constexpr Rgb kSmell{150, 60, 200};
// Plants of season 1, 2, 3 (the robots' scales hold no green).
Rgb plant_colour(int season);

enum class ColourBy { kTau, kFitness, kLineage, kCollision };
const char* colour_by_name(ColourBy c);
// "tau", "fitness", "lineage", "collision"; false for anything else.
bool parse_colour_by(const std::string& name, ColourBy* out);
// The names, for a usage line: "tau, fitness, lineage or collision".
const char* colour_by_names();

// The continuous ramp (dark purple, magenta, orange, yellow) at t in [0, 1]
// (clamped).
Rgb ramp(double t);

// A scale: what a robot's colour says, and the range of a continuous one.
// Tau is drawn on a log scale, fitness linearly.
struct ColourScale {
  ColourBy by = ColourBy::kTau;
  double lo = 50, hi = 3000;
};

// The robot's colour. `mind` may be null (a live swarm whose stats have not
// arrived yet): a mind's quantity then draws grey.
Rgb robot_colour(const ColourScale& s, const BodyInView& body, const MindInView* mind);
inline constexpr Rgb kUnknown{170, 170, 170};

struct LegendEntry {
  Rgb colour;
  std::string label;
  friend bool operator==(const LegendEntry&, const LegendEntry&) = default;
};
struct Legend {
  std::string title;
  bool continuous = false;  // entries are stops of a ramp, lo first
  std::vector<LegendEntry> entries;
};

// For lineage, the `most` largest lineages of the view, by robots, then id.
Legend legend(const ColourScale& s, const ArenaView& v, size_t most = 6);

}  // namespace swarm::view
