#pragma once
// A live swarm as the page sees it, from the samples a passive reader takes
// (core/sample_source.h): the world's latest view (swarm_view) with each
// robot's mind from its stats (swarm_robot_stats, once a second), who sent
// gossip to whom in the last stats round (the radio's per-peer counts), the
// series over the watch (bounded), and whether the swarm is there yet or
// has gone. Time is handed in.

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/arena_view.h"
#include "core/inspected.h"
#include "view/scene.h"
#include "view/series.h"

namespace swarm::view {

class LiveArena {
 public:
  // No view for this long after one: the swarm has ended (the page keeps the last).
  static constexpr int64_t kEndedAfterNs = 3'000'000'000;
  // One series point a second, this many kept (an hour).
  static constexpr size_t kSeriesPoints = 3600;

  explicit LiveArena(uint64_t window_ticks) : window_(window_ticks), series_(kSeriesPoints) {}

  // A sample of swarm_view or swarm_robot_stats (others are ignored);
  // false for one that failed the swarm's checks (`why` says).
  bool take(const InspectedSample& s, int64_t now_ns);

  enum class State { kWaiting, kLive, kEnded };
  State state(int64_t now_ns) const;
  bool has_view() const { return has_view_; }
  // The latest view, with minds once every robot has sent its stats.
  const ArenaView& view() const { return view_; }
  uint64_t window() const { return window_; }
  // Bumped by each new view: the page needs a frame.
  uint64_t version() const { return version_; }
  int64_t view_source_ns() const { return view_source_ns_; }
  int64_t view_received_ns() const { return view_received_ns_; }
  std::vector<Link> links() const;
  const SeriesRing& series() const { return series_; }
  uint64_t series_version() const { return series_version_; }
  // A new robot count or arena (another swarm on the domain): trails restart.
  bool shape_changed_since(uint64_t version) const { return shape_version_ > version; }
  uint64_t shape_version() const { return shape_version_; }

 private:
  void merge_minds();

  struct Robot {
    MindInView mind;
    std::vector<LinkCount> links, before;  // the latest stats' and the ones before
  };
  uint64_t window_;
  ArenaView view_;
  bool has_view_ = false;
  uint64_t version_ = 0, shape_version_ = 0, series_version_ = 0;
  int64_t view_source_ns_ = 0, view_received_ns_ = 0;
  int64_t last_point_ns_ = 0;
  std::unordered_map<uint32_t, Robot> robots_;
  FitnessWindow fitness_{1};
  SeriesRing series_;
};

}  // namespace swarm::view
