#pragma once
// A replay's frames, held in memory so that the page can jump anywhere at
// once: read from a view file (monitor/view_file.h) up to a byte budget;
// past it every other frame is let go (the stride doubles), so that a run
// of any length fits, thinned, rather than cut. The series of the side
// panel is computed while reading, from every frame.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/arena_view.h"
#include "view/scene.h"
#include "view/series.h"

namespace swarm::monitor {
class ViewReader;
}

namespace swarm::view {

class Timeline {
 public:
  // `budget_bytes`: about how much the frames may take.
  explicit Timeline(size_t budget_bytes) : budget_(budget_bytes) {}

  // Reads the rest of `reader`'s frames; `progress(frames read)` now and
  // then. "" at the file's clean end, else why it stopped (the frames
  // before it are kept).
  std::string read(monitor::ViewReader& reader, uint64_t window_ticks,
                   const std::function<void(uint64_t)>& progress = {});
  // One frame (in tick order), with who sent gossip to whom lately (a
  // recording's; a view file has none); thinning keeps the first.
  void add(ArenaView v, const SeriesPoint& point, std::vector<Link> links = {});

  size_t size() const { return frames_.size(); }
  bool empty() const { return frames_.empty(); }
  // The frame at index i, with the shape given (frames keep none).
  ArenaView at(size_t i, const ArenaShape& shape) const;
  const ArenaView& frame(size_t i) const { return frames_[i]; }
  uint64_t tick(size_t i) const { return frames_[i].tick; }
  // The last frame at or before `tick` (the first if it is earlier).
  size_t index_of(uint64_t tick) const;
  // File frames per kept frame: 1, 2, 4, ...
  uint64_t stride() const { return stride_; }
  const std::vector<SeriesPoint>& series() const { return series_; }
  const std::vector<Link>& links(size_t i) const { return links_[i]; }
  size_t bytes() const { return bytes_; }

 private:
  void halve();

  size_t budget_;
  uint64_t stride_ = 1;
  uint64_t seen_ = 0;  // frames offered to add()
  size_t bytes_ = 0;
  std::vector<ArenaView> frames_;
  std::vector<SeriesPoint> series_;  // one per kept frame
  std::vector<std::vector<Link>> links_;  // one per kept frame
};

// Roughly what one frame holds in memory.
size_t frame_bytes(const ArenaView& v);

}  // namespace swarm::view
