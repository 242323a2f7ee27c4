#include "view/timeline.h"

#include <algorithm>

#include "monitor/view_file.h"

namespace swarm::view {

size_t frame_bytes(const ArenaView& v) {
  return sizeof(ArenaView) + v.bodies.size() * sizeof(BodyInView) + v.plants.size() * sizeof(v.plants[0]) +
         v.minds.size() * sizeof(MindInView);
}

std::string Timeline::read(monitor::ViewReader& reader, uint64_t window_ticks,
                           const std::function<void(uint64_t)>& progress) {
  FitnessWindow window(std::max<uint64_t>(window_ticks, 1));
  ArenaView v;
  std::string why;
  uint64_t read = 0;
  while (reader.next(&v, &why)) {
    SeriesPoint p;
    if (point_of(v, &p)) p.fitness_w = window.add(v.tick, p.fitness);
    p.tick = v.tick;
    add(std::move(v), p);
    if (progress && ++read % 4096 == 0) progress(read);
  }
  return why;
}

void Timeline::add(ArenaView v, const SeriesPoint& point, std::vector<Link> links) {
  const bool keep = seen_++ % stride_ == 0;
  if (!keep) return;
  v.shape = {};
  bytes_ += frame_bytes(v) + links.size() * sizeof(Link);
  frames_.push_back(std::move(v));
  series_.push_back(point);
  links_.push_back(std::move(links));
  if (bytes_ > budget_ && frames_.size() > 2) halve();
}

void Timeline::halve() {
  size_t kept = 0;
  bytes_ = 0;
  for (size_t i = 0; i < frames_.size(); i += 2, ++kept) {
    frames_[kept] = std::move(frames_[i]);
    series_[kept] = series_[i];
    links_[kept] = std::move(links_[i]);
    bytes_ += frame_bytes(frames_[kept]) + links_[kept].size() * sizeof(Link);
  }
  frames_.resize(kept);
  series_.resize(kept);
  links_.resize(kept);
  frames_.shrink_to_fit();
  stride_ *= 2;
  // The next frame offered is kept iff it falls on the new stride.
}

ArenaView Timeline::at(size_t i, const ArenaShape& shape) const {
  ArenaView v = frames_[i];
  v.shape = shape;
  return v;
}

size_t Timeline::index_of(uint64_t tick) const {
  const auto it = std::upper_bound(frames_.begin(), frames_.end(), tick,
                                   [](uint64_t t, const ArenaView& f) { return t < f.tick; });
  return it == frames_.begin() ? 0 : size_t(it - frames_.begin()) - 1;
}

}  // namespace swarm::view
