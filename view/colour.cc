#include "view/colour.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace swarm::view {
namespace {

// Ten categorical colours, none of them a plant's green.
constexpr Rgb kLineages[] = {{31, 119, 180}, {255, 127, 14}, {214, 39, 40},  {148, 103, 189}, {140, 86, 75},
                             {227, 119, 194}, {23, 190, 207}, {57, 59, 121}, {240, 200, 8},   {40, 40, 40}};
constexpr size_t kLineageCount = sizeof kLineages / sizeof kLineages[0];

// The ramp's stops, evenly spaced.
constexpr Rgb kRamp[] = {{50, 20, 110}, {120, 28, 130}, {200, 50, 110}, {245, 125, 45}, {250, 215, 60}};
constexpr int kRampLast = sizeof kRamp / sizeof kRamp[0] - 1;

constexpr Rgb kCollided{220, 30, 30};
constexpr Rgb kFree{190, 190, 200};

Rgb lineage_colour(uint64_t lineage) {
  // Mixed, so that ids of one robot's first genomes (consecutive) differ.
  uint64_t h = lineage * 0x9e3779b97f4a7c15ULL;
  h ^= h >> 29;
  return kLineages[h % kLineageCount];
}

// Where `x` sits on the scale, in [0, 1].
double position(const ColourScale& s, double x) {
  if (s.by == ColourBy::kTau) {
    const double lo = std::log(std::max(s.lo, 1.0)), hi = std::log(std::max(s.hi, s.lo + 1.0));
    return (std::log(std::max(x, 1.0)) - lo) / (hi - lo);
  }
  return s.hi > s.lo ? (x - s.lo) / (s.hi - s.lo) : 0.0;
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

}  // namespace

std::string hex(Rgb c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

Rgb plant_colour(int season) {
  switch (season) {
    case 2: return {70, 150, 30};
    case 3: return {20, 140, 110};
    default: return {40, 170, 60};
  }
}

const char* colour_by_name(ColourBy c) {
  switch (c) {
    case ColourBy::kTau: return "tau";
    case ColourBy::kFitness: return "fitness";
    case ColourBy::kLineage: return "lineage";
    case ColourBy::kCollision: return "collision";
  }
  return "?";
}

bool parse_colour_by(const std::string& name, ColourBy* out) {
  for (ColourBy c : {ColourBy::kTau, ColourBy::kFitness, ColourBy::kLineage, ColourBy::kCollision}) {
    if (name == colour_by_name(c)) {
      *out = c;
      return true;
    }
  }
  return false;
}

const char* colour_by_names() { return "tau, fitness, lineage or collision"; }

Rgb ramp(double t) {
  if (!(t > 0)) return kRamp[0];  // also NaN
  if (t >= 1) return kRamp[kRampLast];
  const double at = t * kRampLast;
  const int i = static_cast<int>(at);
  const double f = at - i;
  const Rgb a = kRamp[i], b = kRamp[i + 1];
  auto mix = [f](uint8_t x, uint8_t y) { return static_cast<uint8_t>(std::lround(x + (y - x) * f)); };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

Rgb robot_colour(const ColourScale& s, const BodyInView& body, const MindInView* mind) {
  switch (s.by) {
    case ColourBy::kCollision: return body.collided ? kCollided : kFree;
    case ColourBy::kLineage: return mind ? lineage_colour(mind->lineage) : kUnknown;
    case ColourBy::kTau: return mind && mind->tau > 0 ? ramp(position(s, mind->tau)) : kUnknown;
    case ColourBy::kFitness: return mind ? ramp(position(s, mind->fitness)) : kUnknown;
  }
  return kUnknown;
}

Legend legend(const ColourScale& s, const ArenaView& v, size_t most) {
  Legend out;
  out.title = colour_by_name(s.by);
  switch (s.by) {
    case ColourBy::kCollision:
      out.entries = {{kCollided, "collided"}, {kFree, "free"}};
      break;
    case ColourBy::kLineage: {
      std::map<uint64_t, size_t> robots;
      for (const auto& m : v.minds) ++robots[m.lineage];
      std::vector<std::pair<uint64_t, size_t>> by_size(robots.begin(), robots.end());
      std::stable_sort(by_size.begin(), by_size.end(), [](auto& a, auto& b) { return a.second > b.second; });
      if (by_size.size() > most) by_size.resize(most);
      for (const auto& [id, n] : by_size) {
        char label[48];
        std::snprintf(label, sizeof label, "#%llu (%zu)", static_cast<unsigned long long>(id), n);
        out.entries.push_back({lineage_colour(id), label});
      }
      break;
    }
    case ColourBy::kTau:
    case ColourBy::kFitness: {
      out.continuous = true;
      constexpr int kStops = 5;
      for (int i = 0; i < kStops; ++i) {
        const double t = static_cast<double>(i) / (kStops - 1);
        const double lo = std::max(s.lo, 1.0), hi = std::max(s.hi, lo);
        const double x = s.by == ColourBy::kTau ? std::exp(std::log(lo) + t * (std::log(hi) - std::log(lo)))
                                                : s.lo + t * (s.hi - s.lo);
        out.entries.push_back({ramp(t), s.by == ColourBy::kTau ? std::to_string(std::lround(x)) : number(x)});
      }
      break;
    }
  }
  return out;
}

}  // namespace swarm::view
