#pragma once
// What the distributed swarm's programs share on their command lines beyond
// the experiment's flags (experiment/experiment.h): the DDS domain, the
// Cyclone configuration, DDS Security, and how a robot addresses its
// gossip. Each parser returns "" or what is wrong, for the person.

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "core/gossip_addressing.h"
#include "dds/dds_config.h"
#include "util/flags.h"

namespace swarm::dds {

// --domain, --dds-config, --secure, --run (values) and --multicast (a switch).
std::vector<std::string> network_flag_names();
std::vector<std::string> network_bool_flag_names();

// The --help lines of the flags every process of the swarm takes: the
// experiment's, the network's above, and --log.
inline constexpr const char* kProcessFlagsHelp = R"(  --config FILE     experiment file (as for swarm_run); overrides: --tau --seed
                    --ticks --robots --seasons --out (the run folder)
                    --evaluations --compress (what the monitor writes)
  --domain N        DDS domain id of the body; the radio uses N+1 (default 0,
                    or $SWARM_DOMAIN); every process of one swarm needs the same
  --run NAME        the run's name (or $SWARM_RUN; letters, digits, _ and -):
                    every process of one swarm needs the same, and swarms with
                    different names share a domain without hearing each other
                    (launch/swarm_launch.sh gives each swarm its own)
  --dds-config FILE Cyclone XML to use instead of the built-in loopback one
                    (launch/cyclonedds-lan.xml for a normal LAN)
  --multicast       the built-in configuration with multicast on lo (inside a
                    network namespace made for it: launch/swarm_launch.sh --netns)
  --secure DIR      DDS Security with the CA, certificates and signed
                    permissions in DIR (launch/make_security.sh; or
                    $SWARM_SECURE): only participants with a certificate of
                    that CA join
  --log FILE        log file (default: <run folder>/<process>.log)
)";

// --domain (or $SWARM_DOMAIN), --multicast, --dds-config, --secure (or
// $SWARM_SECURE) and --run (or $SWARM_RUN) into `domain` and `net`; the security identity is the
// program's to set (set_security_identity).
std::string load_network_flags(const util::Flags& flags, uint32_t* domain, NetworkDef* net);

// Unicast discovery on one host gives each participant a numbered pair of
// ports, 2 per participant within the 250 Cyclone keeps per domain: a swarm
// of N robots has N + 2 participants (and an inspector) there. "" when a
// swarm of `robots` fits `net`.
std::string check_unicast_capacity(uint32_t robots, const NetworkDef& net);

// --secure DIR: this participant presents `identity`'s certificate
// (launch/make_security.sh), and says so on `err` ("<program>: DDS
// Security on, ..."). False, with the reason on `err`, when it cannot.
bool set_security_identity(const char* program, const std::string& identity, NetworkDef* net, std::ostream& err);
// The same for robot_node: robot-<id>'s certificate, each of which may
// speak for its robot only. The robot claims its id in `claims_dir`
// (util/id_claim.h); one without an id (*id == kAnyRobotId: a compose
// replica) claims the lowest that no running robot holds, into *id.
bool set_robot_security_identity(uint32_t robots, const std::string& claims_dir, uint32_t* id, NetworkDef* net,
                                 std::ostream& err);

// robot_node's --gossip-writers, --gossip-groups and --max-gossip-writers
// into `out` (defaults: groups of the newscast cache size; 64 writers, 2 x
// the cache size with kCache).
std::string parse_gossip_flags(const util::Flags& flags, uint32_t robots, uint32_t cache_size,
                               GossipAddressing* out);

}  // namespace swarm::dds
