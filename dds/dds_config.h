#pragma once
// Cyclone DDS configuration for the two domains of docs/design.md, "What runs", built as
// XML so that one process can hold both with their own settings: "body"
// (lossless: it stands for the robot's own wiring) and "radio" (gossip,
// where RTPS-level loss can be injected with Internal/Test/XmitLossiness).
//
// A configuration is a base (built in, or a whole file the user gave) and,
// after it, the settings the domain's role needs. Cyclone reads the two as
// successive sources, the later overriding the earlier element by element,
// so the radio keeps its datagram size and loss on a user's file too.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace swarm::dds {

struct NetworkDef {
  // Loopback without multicast (this machine's lo has none): unicast
  // discovery to localhost. MaxAutoParticipantIndex must exceed the number
  // of processes (the default of 9 fails past 9 processes), and 2 ports a
  // participant must fit in the 250 of a domain: past 115 robots, only
  // multicast (no numbered ports) will do.
  // multicast = true: lo (or `interface`) carries multicast, as in a network
  // namespace made for it (docs/distributed.md): the Frame leaves as one
  // send instead of one per robot and discovery needs no peer list.
  bool multicast = false;
  std::string interface = "lo";        // "" = Cyclone's choice
  int max_participant_index = 120;
  std::string fragment_size = "4000B"; // the ~2.2 kB Frame in one fragment
  // Participant lease. A participant renews its liveliness with every peer
  // (a sample, acknowledged) 2 s before the lease ends: with Cyclone's 10 s,
  // every 8 s; with 60 s, once a minute. A killed process is forgotten this
  // much later; the world does not wait for that (its deadline marks a
  // silent robot absent).
  std::string lease_duration = "60 s";
  // Periodic participant announcements (Cyclone: 30 s, or 2 s before the
  // lease ends if sooner). Each round, unicast to all 121 participant ports,
  // costs system calls, but it also repairs discovery after a start-up burst
  // lost an announcement: at 30 s a 50-robot swarm starts in 20-33 s instead
  // of 20, and runs no faster beyond this machine's noise.
  std::string spdp_interval = "8 s";
  // A whole Cyclone XML configuration (file contents); when set it replaces
  // the built-in base above.
  std::string config_xml;
  // Role settings, placed after the base (see radio_network).
  std::string role_fragment_size;      // "" = the base's
  std::string role_max_message_size;   // "" = the base's
  bool single_receive_thread = false;  // Internal/MultipleReceiveThreads false
  std::string role_receive_buffer;     // socket receive buffer to ask for; "" = 1 MiB
  std::string role_heartbeat_interval;  // Internal/HeartbeatInterval; "" = Cyclone's 100 ms
  bool no_shared_memory = false;       // SharedMemory/Enable false
  // General/AllowMulticast for this role; "" = the base's. The radio's
  // groups take "spdp" (DdsRadio).
  std::string role_allow_multicast;
  // The run's name (core/run_partition.h): every endpoint is in partitions
  // named for it, so that two swarms on one domain never mix. "": none.
  std::string run;
  // DDS Security (docs/distributed.md, "Secure mode"): a folder made by
  // launch/make_security.sh, and the certificate this participant presents
  // (world, monitor, inspect, robot-<id>). Empty dir: no security.
  struct Security {
    std::string dir, identity;
  } security;
};

// "" if `s` names a usable security folder and identity; else what is
// missing (a file, or the plugins of this Cyclone).
std::string check_security(const NetworkDef::Security& s);
// Cyclone's security properties for a participant of `s` (name, value),
// to set on its QoS; none when s.dir is empty.
std::vector<std::pair<std::string, std::string>> security_properties(const NetworkDef::Security& s);

// The radio's role: a full newscast message is ~43 kB; in 4000 B fragments
// it is 11 packets, and gossip cuts the 50-robot swarm from 426 to 124
// ticks/s. One datagram per message (loopback carries 64 kB) costs less.
// Large receive buffers (the kernel caps them at net.core.rmem_max):
// discovering 2,450 gossip writers overflows Cyclone's 1 MiB some 250,000
// times at start (40,000 with 16 MiB), and every lost announcement waits for
// the next round. One receive thread (8% more ticks/s than several), and no
// shared memory: the radio's loss is injected on the network path, and
// N x (N-1) gossip writers exhaust iceoryx's publisher ports (512 by
// default; 50 robots make 2,450).
NetworkDef radio_network(NetworkDef body);

// The configuration of domain `id`. `xmit_loss_permille` > 0 makes Cyclone
// drop that share of outgoing RTPS packets of this domain.
std::string domain_config(uint32_t id, const NetworkDef& net, int xmit_loss_permille = 0);

// Domain ids of one swarm: body = base, radio = base + 1. REQUIRES base <= 229.
inline uint32_t body_domain(uint32_t base) { return base; }
inline uint32_t radio_domain(uint32_t base) { return base + 1; }

}  // namespace swarm::dds
