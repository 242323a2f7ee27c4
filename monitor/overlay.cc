#include "monitor/overlay.h"

#include <algorithm>
#include <limits>

namespace swarm::monitor {

OverlayStats overlay_stats(const std::vector<std::vector<uint32_t>>& peers) {
  const uint32_t n = static_cast<uint32_t>(peers.size());
  OverlayStats s;
  if (n == 0) return s;
  std::vector<uint32_t> in_degree(n, 0);
  for (uint32_t i = 0; i < n; ++i) {
    for (uint32_t j : peers[i]) {
      if (j < n && j != i) ++in_degree[j];
    }
  }
  s.min_in_degree = *std::min_element(in_degree.begin(), in_degree.end());

  // Tarjan's strongly connected components, iteratively (a 1,000-robot
  // chain would overflow a recursive one's stack).
  constexpr uint32_t kUnseen = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> index(n, kUnseen), low(n, 0), stack;
  std::vector<uint8_t> on_stack(n, 0);
  struct Frame {
    uint32_t v;
    size_t next;  // the next of peers[v] to look at
  };
  std::vector<Frame> call;
  uint32_t counter = 0;
  for (uint32_t root = 0; root < n; ++root) {
    if (index[root] != kUnseen) continue;
    call.push_back({root, 0});
    index[root] = low[root] = counter++;
    stack.push_back(root);
    on_stack[root] = 1;
    while (!call.empty()) {
      Frame& f = call.back();
      const uint32_t v = f.v;
      if (f.next < peers[v].size()) {
        const uint32_t w = peers[v][f.next++];
        if (w >= n || w == v) continue;
        if (index[w] == kUnseen) {
          index[w] = low[w] = counter++;
          stack.push_back(w);
          on_stack[w] = 1;
          call.push_back({w, 0});
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      if (low[v] == index[v]) {
        uint32_t size = 0, w = 0;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = 0;
          ++size;
        } while (w != v);
        ++s.components;
        s.largest = std::max(s.largest, size);
      }
      call.pop_back();
      if (!call.empty()) low[call.back().v] = std::min(low[call.back().v], low[v]);
    }
  }
  return s;
}

}  // namespace swarm::monitor
