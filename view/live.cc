#include "view/live.h"

#include <algorithm>

namespace swarm::view {

bool LiveArena::take(const InspectedSample& s, int64_t now_ns) {
  if (!s.why.empty()) return false;
  if (const auto* v = std::get_if<ArenaView>(&s.message)) {
    const bool reshaped = !has_view_ || v->bodies.size() != view_.bodies.size() || !(v->shape == view_.shape);
    if (reshaped) {
      ++shape_version_;
      if (has_view_) robots_.clear();  // another swarm: its stats are not these robots'
      fitness_ = FitnessWindow(std::max<uint64_t>(window_, 1));
      series_.clear();
      ++series_version_;
    } else if (v->tick < view_.tick) {
      return true;  // best-effort readers may see one late: the newer stays
    }
    view_ = *v;
    has_view_ = true;
    view_source_ns_ = s.source_ns;
    view_received_ns_ = now_ns;
    ++version_;
    merge_minds();
    SeriesPoint p;
    if (now_ns - last_point_ns_ >= 1'000'000'000 && point_of(view_, &p)) {
      p.fitness_w = fitness_.add(p.tick, p.fitness);
      series_.push(p);
      last_point_ns_ = now_ns;
      ++series_version_;
    }
    return true;
  }
  if (const auto* st = std::get_if<RobotStats>(&s.message)) {
    Robot& r = robots_[st->robot_id];
    r.mind = st->mind;
    r.before = std::move(r.links);
    r.links = st->links;
    return true;
  }
  return true;
}

void LiveArena::merge_minds() {
  view_.minds.clear();
  // Colours from some robots' minds and grey for the rest would read as a
  // pattern: none until every robot has spoken.
  for (uint32_t i = 0; i < view_.bodies.size(); ++i) {
    if (!robots_.count(i)) return;
  }
  view_.minds.reserve(view_.bodies.size());
  for (uint32_t i = 0; i < view_.bodies.size(); ++i) view_.minds.push_back(robots_.at(i).mind);
}

LiveArena::State LiveArena::state(int64_t now_ns) const {
  if (!has_view_) return State::kWaiting;
  return now_ns - view_received_ns_ > kEndedAfterNs ? State::kEnded : State::kLive;
}

std::vector<Link> LiveArena::links() const {
  std::vector<Link> out;
  for (const auto& [id, r] : robots_) {
    for (const auto& now : r.links) {
      uint64_t before = 0;
      for (const auto& b : r.before) {
        if (b.peer == now.peer) before = b.sent;
      }
      if (now.sent > before) out.push_back({id, now.peer, now.sent - before});
    }
  }
  std::sort(out.begin(), out.end(), [](const Link& a, const Link& b) { return a.from != b.from ? a.from < b.from : a.to < b.to; });
  return out;
}

}  // namespace swarm::view
