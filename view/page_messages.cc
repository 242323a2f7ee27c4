#include "view/page_messages.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace swarm::view {
namespace {

using Json = nlohmann::ordered_json;

// Hundredths of a world unit are below a pixel at any size the page has,
// and keep the text short (a float as a double prints 17 digits).
double r2(double x) { return std::round(x * 100) / 100; }

Json item_json(const Item& it) {
  static const char* kKinds[] = {"rect", "line", "disc", "path"};
  Json j;
  j["k"] = kKinds[int(it.kind)];
  Json xy = Json::array();
  for (float v : it.xy) xy.push_back(r2(v));
  j["xy"] = std::move(xy);
  if (it.kind == Item::Kind::kDisc) j["r"] = r2(it.radius);
  if (it.style.filled) j["f"] = hex(it.style.fill);
  if (it.style.stroked) {
    j["s"] = hex(it.style.stroke);
    j["w"] = r2(it.style.line_px);
  }
  if (it.style.alpha != 1) j["a"] = r2(it.style.alpha);
  if (it.style.dashed) j["d"] = 1;
  if (it.robot >= 0) j["robot"] = it.robot;
  return j;
}

Json legend_json(const Legend& l) {
  Json entries = Json::array();
  for (const auto& e : l.entries) entries.push_back({{"colour", hex(e.colour)}, {"label", e.label}});
  return {{"title", l.title}, {"continuous", l.continuous}, {"entries", std::move(entries)}};
}

}  // namespace

std::string hello_json(const Hello& h) {
  Json j;
  j["kind"] = "hello";
  j["mode"] = h.live ? "live" : "replay";
  j["source"] = h.source;
  if (h.live) j["domain"] = h.domain; else j["domain"] = nullptr;
  j["width"] = r2(h.width);
  j["height"] = r2(h.height);
  j["robots"] = h.robots;
  j["first_tick"] = h.first_tick;
  j["last_tick"] = h.last_tick;
  j["frames"] = h.frames;
  j["every"] = h.every;
  j["stride"] = h.stride;
  j["colour_by"] = colour_by_name(h.colour_by);
  j["trail"] = h.trail;
  j["speeds"] = {0.25, 0.5, 1, 2, 4, 8, 16, 32, 64};
  j["window"] = h.window;
  return j.dump();
}

std::string frame_json(const ArenaView& v, const Scene& scene, const ColourScale& scale, const Show& show,
                       const FrameInfo& info) {
  Json j;
  j["kind"] = "frame";
  j["tick"] = v.tick;
  j["season"] = v.season;
  j["index"] = info.index;
  j["playing"] = info.playing;
  j["speed"] = info.speed;
  j["colour_by"] = colour_by_name(show.colour_by);
  j["trail"] = show.trail;
  j["selected"] = show.selected;
  if (info.has_behind) j["behind_ms"] = info.behind_ms; else j["behind_ms"] = nullptr;
  Json items = Json::array();
  for (const auto& it : scene.items) items.push_back(item_json(it));
  j["items"] = std::move(items);
  j["legend"] = legend_json(scene.legend);
  j["caption"] = scene.caption;
  Json robots = Json::array();
  for (size_t i = 0; i < v.bodies.size(); ++i) {
    const BodyInView& b = v.bodies[i];
    const MindInView* mind = i < v.minds.size() ? &v.minds[i] : nullptr;
    robots.push_back({{"id", i}, {"x", r2(b.x)}, {"y", r2(b.y)}, {"heading", std::round(b.heading * 1e4) / 1e4},
                      {"colour", hex(robot_colour(scale, b, mind))}});
  }
  j["robots"] = std::move(robots);
  return j.dump();
}

std::string series_json(const std::vector<SeriesPoint>& points) {
  Json list = Json::array();
  for (const auto& p : points) {
    if (!p.known) continue;  // no minds, no point: not a zero
    list.push_back({p.tick, std::round(p.fitness * 1e6) / 1e6, std::round(p.fitness_w * 1e6) / 1e6, r2(p.mean_tau)});
  }
  Json j;
  j["kind"] = "series";
  j["points"] = std::move(list);
  return j.dump();
}

const char* status_name(Status s) {
  switch (s) {
    case Status::kWaiting: return "waiting";
    case Status::kLive: return "live";
    case Status::kEnded: return "ended";
    case Status::kReplay: return "replay";
    case Status::kError: return "error";
  }
  return "error";
}

std::string status_json(Status s, const std::string& text) {
  Json j;
  j["kind"] = "status";
  j["state"] = status_name(s);
  j["text"] = text;
  return j.dump();
}

std::string parse_command(std::string_view text, Command* out) {
  const Json j = Json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return "not a JSON object";
  if (!j.contains("cmd") || !j["cmd"].is_string()) return "no \"cmd\"";
  const std::string cmd = j["cmd"];
  auto number = [&](const char* field, double lo, double hi) -> std::string {
    if (!j.contains(field) || !j[field].is_number()) return cmd + " wants a number \"" + field + "\"";
    const double v = j[field];
    if (!(v >= lo && v <= hi)) return cmd + ": \"" + field + "\" out of range";
    out->number = v;
    return "";
  };
  using K = Command::Kind;
  if (cmd == "play") { out->kind = K::kPlay; return ""; }
  if (cmd == "pause") { out->kind = K::kPause; return ""; }
  if (cmd == "step") { out->kind = K::kStep; return number("frames", -1e6, 1e6); }
  if (cmd == "speed") { out->kind = K::kSpeed; return number("value", 0, 1e6); }
  if (cmd == "seek") { out->kind = K::kSeek; return number("tick", 0, 1.8e19); }
  if (cmd == "select") { out->kind = K::kSelect; return number("robot", -1, 1e6); }
  if (cmd == "trail") { out->kind = K::kTrail; return number("ticks", 0, 1e12); }
  if (cmd == "colour") {
    out->kind = K::kColour;
    if (!j.contains("by") || !j["by"].is_string() || !parse_colour_by(j["by"].get<std::string>(), &out->colour_by)) {
      return std::string("colour wants \"by\": ") + colour_by_names();
    }
    return "";
  }
  if (cmd == "gossip") {
    out->kind = K::kGossip;
    if (!j.contains("on") || !j["on"].is_boolean()) return "gossip wants a boolean \"on\"";
    out->on = j["on"];
    return "";
  }
  return "unknown command '" + cmd + "'";
}

}  // namespace swarm::view
