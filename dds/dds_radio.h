#pragma once
// The robot-to-robot radio over Cyclone DDS (docs/design.md, "What runs",
// "Newscast and how gossip is addressed"): the "radio" domain, best-effort.
// Addressed, not broadcast: a message to robot d is written into the
// partition of d's group (or d's own, core/gossip_addressing.h), which only
// the robots of that group read, and each keeps only what is addressed to it.
// Within it, each sender writes in a partition of its own
// ("<group's>.from.<k>", core/run_partition.h), and a message whose sender
// is another robot than that partition names is dropped and counted.
//
// send() converts and writes on the caller's thread (a best-effort write
// never blocks); Cyclone's receive thread of the radio domain takes,
// decodes and checks sample shapes in a listener and queues what is ours,
// which receive() hands over (the newscast then validates content). No
// thread of our own: it cost a wake-up per message either way.
// How messages find their destination is RadioDef's GossipAddressing;
// whatever the choice, a message to a peer not yet matched may be lost,
// which newscast's fire-and-forget exchanges absorb.

#include <cstdint>
#include <functional>
#include <string>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "dds/dds_config.h"
#include "dds/dds_convert.h"
#include "dds/dds_entities.h"
#include "dds/sender_of.h"
#include "core/gossip.h"
#include "core/gossip_addressing.h"
#include "core/link_stats.h"
#include "core/radio.h"

struct ddsi_serdata;

namespace swarm::dds {

// The destination of a serialized swarm_gossip sample (its first field),
// without decoding the rest; false if the sample is too short or encoded
// otherwise. For readers that drop copies meant for others.
bool gossip_destination(const ddsi_serdata* sd, uint32_t* out);

// How messages find their destination is the GossipAddressing part
// (core/gossip_addressing.h).
struct RadioDef : GossipAddressing {
  uint32_t domain = 1;        // the radio domain id
  NetworkDef net;
  int xmit_loss_permille = 0; // Cyclone drops this share of outgoing packets
  GossipLimits limits;
  size_t max_queue = 256;     // received, not yet handed over; beyond, dropped (counted)
  // The swarm's robots. kAll makes a writer at start for each, so that
  // discovery of the swarm's writers happens before the run, not during it:
  // made lazily, each new writer's discovery traffic costs the running swarm
  // (Cyclone's discovery thread at 20% of the CPU). kGroups likewise, a
  // writer per group; kCache waits for as many readers (ready()).
  std::vector<uint32_t> peers;
  std::string identity;  // the participant's USER_DATA (core/identity.h)
};

struct RadioCounters {
  uint64_t sent = 0;             // written to DDS
  uint64_t received = 0;         // taken from DDS and handed on
  uint64_t dropped_queue = 0;    // a queue was full
  uint64_t dropped_decode = 0;   // a sample did not decode (shape limits)
  uint64_t dropped_foreign = 0;  // addressed to another robot (must not happen)
  // Sent as another robot than the writer's partition names (issue 33:
  // under DDS Security robot k's certificate writes gossip only as k).
  uint64_t dropped_sender = 0;
  // Of a robot's current incarnation, from another process than the one
  // that numbers it (core/sender_binding.h, IncarnationOwners).
  uint64_t dropped_incarnation = 0;
  uint64_t writers_made = 0;     // gossip writers created (kCache: each one discovered by all)
  uint64_t writers_evicted = 0;  // deleted to stay within max_writers

  uint64_t dropped() const {
    return dropped_queue + dropped_decode + dropped_foreign + dropped_sender + dropped_incarnation;
  }
};
// "N sent, N received; dropped N queue full, N undecodable, N foreign, N
// as another robot, N of another's incarnation; N writers made, N
// evicted": a robot's last log line about its radio.
std::string to_string(const RadioCounters& c);

class DdsRadio : public CountingRadio {
 public:
  DdsRadio(uint32_t self, const RadioDef& def);
  ~DdsRadio() override;

  void send(GossipMessage msg, uint64_t now) override;
  void receive(uint32_t node, uint64_t now, std::vector<GossipMessage>& out) override;

  RadioCounters counters() const;
  std::vector<LinkCount> links() const override;
  uint64_t dropped() const override { return counters().dropped(); }
  std::string summary() const override { return to_string(counters()); }
  // Peers both ways matched: our writer to them found their reader, and
  // their writer to us found ours (the smaller of the two counts).
  uint32_t matched_peers() const;
  // Every writer made at start is matched, and so is our reader by as many.
  bool discovered() const;
  // Gossip writers (ours and everyone's) this participant has learnt of.
  // Without multicast, discovery sends every one of the swarm's N x (N-1)
  // writers to every participant: a robot is matched (discovered()) after
  // the 2 (N-1) that concern it, and the rest, left to stream during the
  // run, slow its first 30-40 s to half speed. Waiting for all of them
  // moves that into the start. Reads Cyclone's DCPSPublication topic; call
  // stop_counting() once done to free it.
  uint64_t gossip_writers_known();
  // Gossip readers (ours included) known, from DCPSSubscription likewise.
  uint64_t gossip_readers_known();
  // The writers (kAll: N x min(N-1, max_writers); kGroups: N x min(G,
  // max_writers), less the groups that hold only the writer's robot) or
  // readers (kCache: N) the swarm has, that ready() waits for.
  uint64_t endpoints_expected() const;
  // Discovery is far enough for the run: kAll and kGroups discovered() and
  // every writer of the swarm known; kCache every reader known (a writer
  // made later matches at once on our side).
  bool ready();
  // Until ready(), `timeout_s` passes, or `poll` (called between looks, for
  // the caller's other DDS work) returns false; logs what it found and
  // frees the discovery readers (stop_counting()). The seconds it took.
  double await_ready(double timeout_s, const std::function<bool()>& poll);
  void stop_counting();

 private:
  static void on_data_available(dds_entity_t reader, void* arg);
  void take(dds_entity_t reader);  // every gossip sample, ours into inbox_
  // One of ours, from `writer` (as `reader` matched it).
  void decode(const ddsi_serdata* sd, dds_entity_t reader, dds_instance_handle_t writer);
  Entity& writer_for(uint32_t group);
  uint32_t matched_peers_locked() const;  // writers_mu_ held

  uint32_t self_;
  RadioDef def_;
  std::shared_ptr<Entity> domain_;
  Entity participant_;
  Entity topic_;
  Entity subscriber_;
  Entity reader_;
  Entity publications_;   // DCPSPublication, until stop_counting()
  Entity subscriptions_;  // DCPSSubscription, likewise
  uint64_t writers_known_ = 0, readers_known_ = 0;
  uint64_t endpoints_expected_ = 0;  // fixed by def_ at construction
  mutable std::mutex writers_mu_;  // writers_, lru_ (send() may evict) and send_wire_
  std::map<uint32_t, std::pair<Entity, Entity>> writers_;  // group -> (publisher, writer)
  std::list<uint32_t> lru_;                                // most recent first

  mutable std::mutex mu_;
  std::vector<GossipMessage> inbox_;
  // decode()'s buffers, kept between messages. The listener runs on the
  // receive thread and, for a write of our own process, on the writer's.
  std::mutex recv_mu_;
  swarm_dds_Gossip recv_wire_{};
  SenderOf sender_of_;  // the robot each writer's partition names (recv_mu_)
  IncarnationOwners owners_;  // mu_
  WireGossip send_wire_;  // send()'s buffers, kept between messages (writers_mu_)
  RadioCounters counters_;
  LinkStats links_;
  uint32_t incarnation_;
};

}  // namespace swarm::dds
