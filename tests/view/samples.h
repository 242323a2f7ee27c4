#pragma once
// What a passive reader hands swarm_view (core/inspected.h), made by hand:
// the world's view of the small arena, and a robot's stats.

#include "core/inspected.h"
#include "tests/view/small_arena.h"

namespace swarm::view::test {

// The small arena at `tick`, without minds: over DDS they come with the stats.
inline InspectedSample view_sample(uint64_t tick, int64_t source_ns, int64_t received_ns = 0) {
  InspectedSample s;
  s.topic = "swarm_view";
  s.source_ns = source_ns;
  s.received_ns = received_ns;
  ArenaView v = small_arena();
  v.tick = tick;
  v.minds.clear();
  s.message = v;
  return s;
}

// Robot `robot`'s stats: its mind, and the messages it has sent `peer` so far.
inline InspectedSample stats_sample(uint32_t robot, const MindInView& mind, uint32_t peer, uint64_t sent,
                                    int64_t received_ns = 0) {
  InspectedSample s;
  s.topic = "swarm_robot_stats";
  s.received_ns = received_ns;
  RobotStats st;
  st.robot_id = robot;
  st.mind = mind;
  LinkCount l;
  l.peer = peer;
  l.sent = sent;
  st.links = {l};
  s.message = st;
  return s;
}

}  // namespace swarm::view::test
