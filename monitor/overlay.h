#pragma once
// The newscast overlay as the monitor sees it: a directed graph in which
// robot i points at robot j when i's cache holds j's item (i knows j), drawn
// from each robot's latest report. Gossip can carry a genome from any robot
// to any other only while the graph is strongly connected; components,
// the largest one and the least in-degree say how close it is to breaking
// (Jelasity et al.'s connectivity and in-degree measures for newscast).

#include <cstdint>
#include <vector>

namespace swarm::monitor {

struct OverlayStats {
  uint32_t components = 0;      // strongly connected components (1: connected)
  uint32_t largest = 0;         // robots in the largest of them
  uint32_t min_in_degree = 0;   // how many caches hold the least-known robot
};

// `peers[i]`: the robots whose items robot i's cache holds (ids outside
// [0, peers.size()) and self-references are ignored).
OverlayStats overlay_stats(const std::vector<std::vector<uint32_t>>& peers);

}  // namespace swarm::monitor
