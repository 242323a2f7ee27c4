#pragma once
// How a robot addresses its gossip between processes (docs/distributed.md,
// "What the start-up costs"): which writers it makes, into which partition
// a message to a robot goes, and how many endpoints the swarm has once
// discovered. Discovery announces every writer to every participant, so on
// unicast the swarm's writers, not its messages, decide the start-up.
// Pure: dds::DdsRadio carries it out, the inspector reads its partitions.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/gossip.h"

namespace swarm {

enum class GossipWriters {
  // A writer per destination partition, made at start for every peer (up
  // to max_writers): N x (N-1) writers, all discovered before the run,
  // none during it.
  kAll,
  // The same writers made on first use, at most max_writers of them (the
  // least recently used goes): the robot starts once it knows the swarm's
  // N readers, and pays for each new writer's discovery during the run.
  kCache,
  // The robots in `groups` groups (robot d in group d mod G), a writer per
  // group, made at start like kAll's: min(G, N-1) writers per robot, N x G
  // in the swarm. A message goes to every robot of its destination's group,
  // and each reader keeps only what is addressed to it: on unicast about
  // N/G copies travel. G = 1 is one writer per robot and every message to all.
  kGroups,
};

// "all", "cache", "groups"; false for anything else.
bool parse_gossip_writers(const std::string& s, GossipWriters* out);
const char* to_string(GossipWriters w);

struct GossipAddressing {
  GossipWriters writers = GossipWriters::kGroups;
  uint32_t groups = kDefaultCacheSize;  // kGroups: G >= 1 (robot_node: the newscast cache size c)
  size_t max_writers = 64;

  // The partition group a message to robot `dest` is written into: its own
  // (kAll, kCache) or its group's (kGroups).
  uint32_t group_of(uint32_t dest) const;
  // "robot.<k>" or, with kGroups, "group.<k>".
  std::string partition(uint32_t group) const;
  // The groups robot `r` writes to from the start (kAll, kGroups), at most
  // max_writers, in the order of `peers` (the swarm's robots).
  std::vector<uint32_t> groups_written_by(uint32_t r, const std::vector<uint32_t>& peers) const;
  // What a robot's radio waits to know before the run: kAll and kGroups the
  // swarm's writers made at start (for each robot, groups_written_by);
  // kCache its readers (one per robot).
  uint64_t endpoints_expected(const std::vector<uint32_t>& peers) const;
};

// The partitions that carry the gossip to robots 0 .. receivers-1 (0: to
// every robot): theirs (kAll, kCache) and their groups' in a swarm whose
// robots address it in `groups` groups (kGroups), each sender's within
// them ("robot.3.from.*"). What the inspector reads: a partition no writer
// uses costs nothing.
std::vector<std::string> gossip_partitions(uint32_t receivers, uint32_t groups);

}  // namespace swarm
