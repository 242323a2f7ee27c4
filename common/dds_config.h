#pragma once
// Cyclone DDS configuration for the two domains of DESIGN.md §1, built as
// XML so that one process can hold both with their own settings: "body"
// (lossless: it stands for the robot's own wiring) and "radio" (gossip,
// where RTPS-level loss can be injected with Internal/Test/XmitLossiness).

#include <cstdint>
#include <string>

namespace swarm::dds {

struct NetworkDef {
  // Loopback without multicast (this machine's lo has none): unicast
  // discovery to localhost. MaxAutoParticipantIndex must exceed the number
  // of processes (the default of 9 fails past 9 processes).
  bool multicast = false;
  std::string interface = "lo";        // "" = Cyclone's choice
  int max_participant_index = 120;
  std::string fragment_size = "4000B"; // the ~2.2 kB Frame in one fragment
  std::string max_message_size = "";   // "" = Cyclone's default
  bool single_receive_thread = false;  // Internal/MultipleReceiveThreads false
  // A whole Cyclone XML configuration (file contents); when set it is used
  // as given for the body domain (the radio domain adds its loss to it).
  std::string config_xml;
};

// The configuration of domain `id`. `xmit_loss_permille` > 0 makes Cyclone
// drop that share of outgoing RTPS packets of this domain.
// For the radio: a full newscast message is ~43 kB; in 4000 B fragments that
// was 11 packets a message, and gossip cut the 50-robot swarm from 426 to
// 124 ticks/s. One datagram per message (loopback carries 64 kB) costs less.
NetworkDef radio_network(NetworkDef body);
std::string domain_config(uint32_t id, const NetworkDef& net, int xmit_loss_permille = 0);

// Domain ids of one swarm: body = base, radio = base + 1. REQUIRES base <= 229.
inline uint32_t body_domain(uint32_t base) { return base; }
inline uint32_t radio_domain(uint32_t base) { return base + 1; }

}  // namespace swarm::dds
