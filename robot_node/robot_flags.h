#pragma once
// The robot_node program's own flags (beyond the experiment's and the
// network's, dds/network_flags.h): what they say in --help, and parsing
// them into a RobotProcessDef.

#include <cstdint>
#include <string>
#include <vector>

#include "robot_node/robot_process.h"
#include "util/flags.h"

namespace swarm::robot {

// --help: the head, then the process flags every program shares, then the tail.
inline constexpr const char* kRobotNodeUsage = R"(usage: robot_node [--id N] [options]

One robot of the distributed swarm. Without --id it asks the world server
for a free id (so a container orchestrator can start N identical robots).

  --id N            this robot's id, 0..robots-1
)";
inline constexpr const char* kRobotNodeUsageTail = R"(  --checkpoint-every K  checkpoint at every K-th evaluation end (default 1)
                    and always on SIGTERM; <run folder>/robots/robot-<id>.pb
  --radio-loss-permille P  Cyclone drops P per mille of this robot's outgoing
                    gossip packets (Internal/Test/XmitLossiness; default 0)
  --idle-timeout S  exit 1 if no world answers, or no frame comes, for S
                    seconds (default 30): the world is gone. Before the
                    first frame the robot waits while the world's frame
                    writer is matched (the world waits for every robot up
                    to its --start-timeout); a killed world unmatches when
                    its DDS lease ends (60 s)
  --join-timeout S  exit 1 if no world answers our join within S seconds
                    (default: --idle-timeout; launch/swarm_launch.sh gives
                    120, the world's --start-timeout: 100 robots starting
                    at once on two cores take more than 30 s to discover
                    each other)
  --discovery-timeout S  wait at most S seconds for the radio to learn the
                    swarm's gossip endpoints before saying ready (default 90;
                    at most 5 for a robot resuming from its checkpoint: it
                    joins a running swarm, some of whose robots may be dead)
  --gossip-writers MODE  how gossip is addressed (every robot of a swarm
                    must use the same; docs/distributed.md): groups (the
                    default: a writer per group of robots, --gossip-groups
                    of them, made and discovered before the run; each
                    robot keeps what is addressed to it), all (a writer per
                    destination, likewise), cache (writers per destination
                    made on first use, at most --max-gossip-writers)
  --gossip-groups G  groups for --gossip-writers groups (default: the
                    newscast cache size)
  --max-gossip-writers K  writers kept, the least recently used goes
                    (default 64; with cache, 2 x the newscast cache size)
  --help            this text
A robot the experiment's crash entries kill (core/crash_plan.h) dies by
SIGKILL on the frame of its crash tick; started again with its id, it waits
for its restart tick and resumes from its checkpoint, or, killed for good,
exits 0.
Exit status: 0 done (the world said so, or its last tick answered), 1 failed
(no free id, or the world gone), 2 bad input (or --id held by another running
robot), 130 stopped by SIGINT/SIGTERM first. The last line on stderr gives
the samples dropped by reason and the exit status.
)";

// The flags parse_robot_flags reads (--id, --checkpoint-every,
// --radio-loss-permille, --idle-timeout, --join-timeout, --discovery-timeout).
std::vector<std::string> robot_flag_names();

// Into `def` (id, checkpoint_every, idle_s, join_s, discovery_s) and
// `radio_loss_permille`, for a swarm of `robots`. "" or what is wrong.
std::string parse_robot_flags(const util::Flags& flags, uint32_t robots, RobotProcessDef* def,
                              uint64_t* radio_loss_permille);

}  // namespace swarm::robot
