#include "view/recorded.h"

#include "monitor/swarm_metrics.h"
#include "monitor/view_file.h"

namespace swarm::view {

RecordedReplay::RecordedReplay(size_t budget_bytes)
    : arena_(monitor::MetricsDef{}.window), window_(monitor::MetricsDef{}.window) {
  replay_.timeline = Timeline(budget_bytes);
}

void RecordedReplay::add(const InspectedSample& s) {
  arena_.take(s, s.received_ns);
  if (arena_.version() == version_) return;
  version_ = arena_.version();
  const ArenaView& v = arena_.view();
  Timeline& t = replay_.timeline;
  if (!t.empty() && (v.bodies.size() != t.frame(0).bodies.size() || !(v.shape == replay_.shape))) {
    return;  // another swarm on the domain: the replay is of the first
  }
  if (t.empty()) replay_.shape = v.shape;
  SeriesPoint p;
  p.tick = v.tick;
  if (point_of(v, &p)) p.fitness_w = window_.add(v.tick, p.fitness);
  t.add(v, p, arena_.links());
}

Replay RecordedReplay::finish(const std::string& source, const std::string& fault) {
  replay_.source = source;
  replay_.fault = fault;
  if (replay_.timeline.empty() && fault.empty()) {
    replay_.fault = source + ": a recording without swarm_view samples (record them: swarm_inspect record, "
                             "its default topics, from a swarm whose world has --view-hz above 0)";
  }
  proto::ViewHeader& h = replay_.header;
  h.set_format(monitor::kViewFormat);
  if (!replay_.timeline.empty()) h.set_robots(uint32_t(replay_.timeline.frame(0).bodies.size()));
  h.set_every(0);  // the world's views come by its clock: ticks apart unevenly
  monitor::save_shape(replay_.shape, h.mutable_shape());
  h.mutable_experiment()->mutable_output()->set_window(monitor::MetricsDef{}.window);
  return std::move(replay_);
}

}  // namespace swarm::view
