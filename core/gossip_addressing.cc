#include "core/gossip_addressing.h"

#include <algorithm>

namespace swarm {
namespace {

std::string partition_name(bool grouped, uint32_t group) {
  return (grouped ? "group." : "robot.") + std::to_string(group);
}

}  // namespace

bool parse_gossip_writers(const std::string& s, GossipWriters* out) {
  for (GossipWriters w : {GossipWriters::kAll, GossipWriters::kCache, GossipWriters::kGroups}) {
    if (s == to_string(w)) {
      *out = w;
      return true;
    }
  }
  return false;
}

const char* to_string(GossipWriters w) {
  switch (w) {
    case GossipWriters::kAll: return "all";
    case GossipWriters::kCache: return "cache";
    case GossipWriters::kGroups: return "groups";
  }
  return "?";
}

uint32_t GossipAddressing::group_of(uint32_t dest) const {
  return writers == GossipWriters::kGroups ? dest % groups : dest;
}

std::string GossipAddressing::partition(uint32_t group) const {
  return partition_name(writers == GossipWriters::kGroups, group);
}

std::vector<uint32_t> GossipAddressing::groups_written_by(uint32_t r, const std::vector<uint32_t>& peers) const {
  std::vector<uint32_t> out;
  for (uint32_t p : peers) {
    const uint32_t g = group_of(p);
    if (p != r && out.size() < max_writers && std::find(out.begin(), out.end(), g) == out.end()) out.push_back(g);
  }
  return out;
}

uint64_t GossipAddressing::endpoints_expected(const std::vector<uint32_t>& peers) const {
  if (writers == GossipWriters::kCache) return peers.size();
  uint64_t n = 0;
  for (uint32_t r : peers) n += groups_written_by(r, peers).size();
  return n;
}

std::vector<std::string> gossip_partitions(uint32_t receivers, uint32_t groups) {
  if (receivers == 0) return {"robot.*", "group.*"};
  std::vector<std::string> out;
  const auto add = [&out](std::string p) {
    if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(std::move(p));
  };
  // Each sender writes in a partition of its own within these.
  for (uint32_t k = 0; k < receivers; ++k) add(partition_name(false, k) + ".from.*");
  for (uint32_t k = 0; k < receivers && groups > 0; ++k) add(partition_name(true, k % groups) + ".from.*");
  return out;
}

}  // namespace swarm
