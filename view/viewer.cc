#include "view/viewer.h"

#include <algorithm>
#include <cmath>

#include "view/scales.h"
#include "view/scene.h"

namespace swarm::view {
Viewer::Viewer(const Replay* replay, ColourBy colour_by, uint64_t trail)
    : replay_(replay), colour_by_(colour_by), trail_(trail) {
  ColourScale s = scale_of(&replay->header, ColourBy::kFitness);
  for (size_t i = 0; i < replay->timeline.size(); ++i) widen(&s, replay->timeline.frame(i));
  fitness_hi_ = s.hi;
}

Viewer::Viewer(const LiveArena* arena, uint32_t domain, ColourBy colour_by, uint64_t trail)
    : arena_(arena), domain_(domain), colour_by_(colour_by), trail_(trail) {}

void Viewer::open(uint64_t client) {
  Page& p = pages_[client];
  p.show.colour_by = colour_by_;
  p.show.trail = trail_;
  if (replay_ && !replay_->timeline.empty()) p.playback.emplace(replay_->timeline.size());
  p.scale = scale_of(nullptr, colour_by_);
}

void Viewer::close(uint64_t client) { pages_.erase(client); }

std::string Viewer::command(uint64_t client, std::string_view text) {
  const auto it = pages_.find(client);
  if (it == pages_.end()) return "no such page";
  Command c;
  if (auto e = parse_command(text, &c); !e.empty()) return e;
  it->second.commands.push_back(c);
  return "";
}

ColourScale Viewer::replay_scale(ColourBy by) const {
  ColourScale s = scale_of(&replay_->header, by);
  if (by == ColourBy::kFitness) s.hi = fitness_hi_;
  return s;
}

void Viewer::apply(Page& p, const Command& c) {
  using K = Command::Kind;
  p.frame_due = true;
  Playback* pb = p.playback ? &*p.playback : nullptr;
  switch (c.kind) {
    case K::kPlay: if (pb) pb->play(); break;
    case K::kPause: if (pb) pb->pause(); break;
    case K::kStep: if (pb) pb->step(long(c.number)); break;
    case K::kSpeed: if (pb) pb->set_speed(c.number); break;
    case K::kSeek: if (pb) pb->seek(replay_->timeline.index_of(uint64_t(c.number))); break;
    case K::kSelect: p.show.selected = int(c.number); break;
    case K::kColour:
      p.show.colour_by = c.colour_by;
      p.scale = scale_of(nullptr, c.colour_by);
      break;
    case K::kTrail:
      p.show.trail = uint64_t(c.number);
      p.trails.reset();
      break;
    case K::kGossip: p.show.gossip = c.on; break;
  }
}

Hello Viewer::hello() const {
  Hello h;
  h.colour_by = colour_by_;
  h.trail = trail_;
  if (replay_) {
    const Timeline& t = replay_->timeline;
    h.source = replay_->source;
    h.width = replay_->shape.width;
    h.height = replay_->shape.height;
    h.robots = replay_->header.robots();
    h.frames = t.size();
    if (!t.empty()) {
      h.first_tick = t.tick(0);
      h.last_tick = t.tick(t.size() - 1);
    }
    h.every = replay_->header.every();
    h.stride = t.stride();
    h.window = replay_->header.experiment().output().window();
    return h;
  }
  h.live = true;
  h.domain = domain_;
  h.source = "domain " + std::to_string(domain_);
  h.width = arena_->view().shape.width;
  h.height = arena_->view().shape.height;
  h.robots = arena_->view().bodies.size();
  h.window = arena_->window();
  return h;
}

std::vector<Outgoing> Viewer::step(double seconds, int64_t now_ns) {
  std::vector<Outgoing> out;
  for (auto& [id, p] : pages_) {
    for (const auto& c : p.commands) apply(p, c);
    p.commands.clear();
    if (replay_) step_replay(id, p, seconds, &out); else step_live(id, p, now_ns, &out);
  }
  return out;
}

void Viewer::step_replay(uint64_t id, Page& p, double seconds, std::vector<Outgoing>* out) {
  const Timeline& t = replay_->timeline;
  auto status = [&](Status s, const std::string& text) {
    std::string m = status_json(s, text);
    if (m != p.status_sent) out->push_back({id, p.status_sent = std::move(m)});
  };
  if (!p.playback) {  // nothing to show: why
    status(Status::kError, replay_->fault.empty() ? replay_->source + ": no frames" : replay_->fault);
    return;
  }
  if (!p.hello_sent) {
    out->push_back({id, hello_json(hello())});
    p.hello_sent = true;
  }
  if (!replay_->fault.empty()) {
    status(Status::kError, replay_->fault + "; showing the " + std::to_string(t.size()) + " frames before it");
  } else {
    status(Status::kReplay, "replay of " + replay_->source + ": " + std::to_string(t.size()) + " frames, ticks " +
                                std::to_string(t.tick(0)) + " to " + std::to_string(t.tick(t.size() - 1)));
  }
  Playback& pb = *p.playback;
  if (pb.advance(seconds)) p.frame_due = true;
  p.since_series += seconds;
  if (p.frame_due) {
    const size_t i = pb.index();
    const ArenaView v = t.at(i, replay_->shape);
    Trails trails(p.show.trail);
    if (p.show.trail > 0) {
      for (size_t j = t.index_of(v.tick > p.show.trail ? v.tick - p.show.trail : 0); j <= i; ++j) trails.add(t.frame(j));
    }
    SceneDef sd;
    sd.scale = replay_scale(p.show.colour_by);
    sd.selected = p.show.selected;
    sd.trails = p.show.trail > 0;
    sd.gossip = p.show.gossip;
    FrameInfo info;
    info.index = long(i);
    info.playing = pb.playing();
    info.speed = pb.speed();
    out->push_back({id, frame_json(v, make_scene(v, sd, &trails, t.links(i)), sd.scale, p.show, info)});
    p.frame_due = false;
    // The curves to the frame shown: once a second while playing, at once on a jump.
    if (p.series_index != i && (p.series_due || p.since_series >= 1 || !pb.playing())) {
      out->push_back({id, series_json(thinned(t.series(), i, kSeriesPoints))});
      p.series_index = i;
      p.since_series = 0;
      p.series_due = false;
    }
  }
}

void Viewer::step_live(uint64_t id, Page& p, int64_t now_ns, std::vector<Outgoing>* out) {
  const std::string domain = "domain " + std::to_string(domain_);
  const LiveArena::State state = arena_->state(now_ns);
  std::string m;
  if (state == LiveArena::State::kWaiting) {
    m = status_json(Status::kWaiting, "waiting for a swarm on " + domain + " (no swarm_view sample yet)");
  } else if (state == LiveArena::State::kEnded) {
    m = status_json(Status::kEnded, "the swarm on " + domain + " has ended: no sample for " +
                                        std::to_string(LiveArena::kEndedAfterNs / 1000000000) + " s since tick " +
                                        std::to_string(arena_->view().tick) + " (the last state stays)");
  } else {
    m = status_json(Status::kLive, "live: " + domain);
  }
  if (m != p.status_sent) out->push_back({id, p.status_sent = std::move(m)});
  if (!arena_->has_view()) return;
  if (!p.hello_sent || arena_->shape_changed_since(p.shape_sent)) {
    out->push_back({id, hello_json(hello())});
    p.hello_sent = true;
    p.shape_sent = arena_->shape_version();
    p.trails.reset();
  }
  const ArenaView& v = arena_->view();
  const bool fresh = arena_->version() != p.version_sent;
  if (!p.trails) p.trails = std::make_unique<Trails>(p.show.trail);
  if (fresh) p.trails->add(v);
  if (fresh || p.frame_due) {
    widen(&p.scale, v);
    SceneDef sd;
    sd.scale = p.scale;
    sd.selected = p.show.selected;
    sd.trails = p.show.trail > 0;
    sd.gossip = p.show.gossip;
    FrameInfo info;
    info.has_behind = true;
    info.behind_ms = (now_ns - arena_->view_source_ns()) / 1000000;
    out->push_back({id, frame_json(v, make_scene(v, sd, p.trails.get(), arena_->links()), sd.scale, p.show, info)});
    p.version_sent = arena_->version();
    p.frame_due = false;
  }
  if (arena_->series_version() != p.series_sent) {
    const auto& ring = arena_->series().points();
    const std::vector<SeriesPoint> all(ring.begin(), ring.end());
    out->push_back({id, series_json(thinned(all, all.size() - 1, kSeriesPoints))});
    p.series_sent = arena_->series_version();
  }
}

}  // namespace swarm::view
