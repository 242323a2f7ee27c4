#include "view/render.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <ostream>

#include "monitor/view_file.h"
#include "util/stop.h"
#include "view/behaviour.h"
#include "view/canvas.h"
#include "view/scales.h"
#include "view/scene.h"
#include "view/video.h"

namespace swarm::view {
namespace {
namespace fs = std::filesystem;

std::string ticks_of(const monitor::ViewReader& r) { return "every " + std::to_string(r.header().every()) + " ticks"; }

int render_png(const RenderDef& def, monitor::ViewReader& reader, std::ostream& out, std::ostream& err) {
  Trails trails(def.trail_ticks);
  ArenaView v, shown;
  bool have = false;
  std::string why;
  ColourScale scale = scale_of(&reader.header(), def.colour_by);
  while (!util::stop_requested() && reader.next(&v, &why)) {
    if (v.tick > def.tick) break;
    if (def.trail_ticks > 0) trails.add(v);  // it keeps only its window
    widen(&scale, v);
    shown = std::move(v);
    have = true;
  }
  if (!why.empty()) {
    err << "swarm_view: " << why << "\n";
    return 1;
  }
  if (util::stop_requested()) {
    err << "swarm_view: stopped; no picture written\n";
    return 130;
  }
  if (!have) {
    err << "swarm_view: --tick " << def.tick << ": the file's first frame is later (" << ticks_of(reader) << ")\n";
    return 2;
  }
  if (def.tick != RenderDef::kLast && shown.tick != def.tick) {
    err << "swarm_view: no frame at tick " << def.tick << " (" << ticks_of(reader) << "): drawing tick " << shown.tick
        << "\n";
  }
  SceneDef sd;
  sd.scale = scale;
  sd.selected = def.selected;
  Canvas canvas(def.width, def.height);
  canvas.paint(make_scene(shown, sd, def.trail_ticks ? &trails : nullptr, {}));
  const std::string part = def.png + ".part";
  if (auto e = canvas.write_png(part); !e.empty()) {
    err << "swarm_view: " << e << "\n";
    return 1;
  }
  std::error_code ec;
  fs::rename(part, def.png, ec);
  if (ec) {
    err << "swarm_view: " << def.png << ": " << ec.message() << "\n";
    return 1;
  }
  out << def.png << ": tick " << shown.tick << ", season " << shown.season << ", " << shown.bodies.size()
      << " robots, coloured by " << colour_by_name(def.colour_by) << "\n";
  return 0;
}

int render_mp4(const RenderDef& def, monitor::ViewReader& reader, std::ostream& out, std::ostream& err) {
  Mp4Writer video;
  if (auto e = video.open(def.mp4, def.width, def.height, def.fps); !e.empty()) {
    err << "swarm_view: " << e << "\n";
    return e.rfind("--size", 0) == 0 ? 2 : 1;
  }
  Canvas canvas(def.width, def.height);
  Trails trails(def.trail_ticks);
  SceneDef sd;
  sd.scale = scale_of(&reader.header(), def.colour_by);
  sd.selected = def.selected;
  ArenaView v;
  std::string why;
  uint64_t index = 0, next_frame = 0, first = 0, last = 0;  // file frames in range; video frames made
  auto tick_start = std::chrono::steady_clock::now();
  const auto started = tick_start;
  while (reader.next(&v, &why)) {
    if (util::stop_requested()) {
      err << "swarm_view: stopped; no video written\n";
      return 130;
    }
    if (v.tick > def.to) break;
    if (def.trail_ticks > 0) trails.add(v);
    if (v.tick < def.from) continue;
    if (index == 0) first = v.tick;
    last = v.tick;
    widen(&sd.scale, v);
    // Video frames k with index <= k * speed < index + 1 show this frame.
    bool painted = false;
    while (double(next_frame) * def.speed < double(index + 1)) {
      if (!painted) canvas.paint(make_scene(v, sd, def.trail_ticks ? &trails : nullptr, {}));
      painted = true;
      if (auto e = video.write(canvas.pixels(), canvas.stride()); !e.empty()) {
        err << "swarm_view: " << e << "\n";
        return 1;
      }
      ++next_frame;
    }
    ++index;
    const auto now = std::chrono::steady_clock::now();
    if (!def.quiet && now - tick_start >= std::chrono::seconds(10)) {
      tick_start = now;
      err << "swarm_view: tick " << v.tick << ", " << video.frames() << " video frames\n";
    }
  }
  if (!why.empty()) {
    err << "swarm_view: " << why << "\n";
    return 1;
  }
  if (video.frames() == 0) {
    err << "swarm_view: no frame of the file lies in ticks " << def.from << ".." << def.to << "\n";
    return 2;
  }
  if (auto e = video.close(); !e.empty()) {
    err << "swarm_view: " << e << "\n";
    return 1;
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  out << def.mp4 << ": " << video.frames() << " frames at " << def.fps << " fps, ticks " << first << ".." << last
      << " (" << index << " frames of the file), made in " << std::lround(s * 10) / 10.0 << " s\n";
  return 0;
}

}  // namespace

int render(const RenderDef& def, std::ostream& out, std::ostream& err) {
  // Refused before the file is read: a long render should not fail at its end.
  const std::string& target = def.png.empty() ? def.mp4 : def.png;
  const fs::path folder = fs::path(target).parent_path();
  if (!folder.empty() && !fs::is_directory(folder)) {
    err << "swarm_view: " << (def.png.empty() ? "--mp4 " : "--png ") << target << ": no folder " << folder.string()
        << "\n";
    return 2;
  }
  monitor::ViewReader reader;
  if (auto why = reader.open(def.source); !why.empty()) {
    err << "swarm_view: " << why << "\n";
    return 1;
  }
  if (def.selected >= 0 && uint64_t(def.selected) >= reader.header().robots()) {
    err << "swarm_view: --robot " << def.selected << ": the run has robots 0 to " << reader.header().robots() - 1
        << "\n";
    return 2;
  }
  return def.png.empty() ? render_mp4(def, reader, out, err) : render_png(def, reader, out, err);
}

int behaviour(const std::string& source, uint64_t window_ticks, std::ostream& out, std::ostream& err) {
  monitor::ViewReader reader;
  if (auto why = reader.open(source); !why.empty()) {
    err << "swarm_view: " << why << "\n";
    return 1;
  }
  BehaviourMeter meter(reader.header().every(), window_ticks);
  ArenaView v;
  std::string why;
  while (!util::stop_requested() && reader.next(&v, &why)) meter.add(v);
  if (!why.empty()) {
    err << "swarm_view: " << why << "\n";
    return 1;
  }
  if (util::stop_requested()) return 130;
  print_behaviour(meter.windows(), out);
  return 0;
}

}  // namespace swarm::view
