#pragma once
// A recording of a live swarm (swarm_inspect record: swarm_view and
// swarm_robot_stats among its topics), decoded by the program, made into a
// replay like a view file's: each world's view a frame, with the minds of
// the robots' latest stats and who sent gossip to whom in their last round,
// as a live watch would have shown it (view/live.h) at the time recorded.

#include <cstddef>
#include <string>

#include "core/inspected.h"
#include "view/live.h"
#include "view/viewer.h"

namespace swarm::view {

class RecordedReplay {
 public:
  explicit RecordedReplay(size_t budget_bytes);
  // The samples in recorded order.
  void add(const InspectedSample& s);
  size_t frames() const { return replay_.timeline.size(); }
  // The replay of `source`; `fault` is why the reading stopped ("" at the end).
  Replay finish(const std::string& source, const std::string& fault);

 private:
  LiveArena arena_;
  FitnessWindow window_;
  Replay replay_;
  uint64_t version_ = 0;
};

}  // namespace swarm::view
