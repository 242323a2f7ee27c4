#pragma once
// swarm_inspect's eyes on a live swarm (issue 15): a passive participant on
// the swarm's body domain D and radio domain D+1. Its readers are all
// best-effort: a reliable writer sends to such a reader but never waits for
// its acknowledgements nor repeats a sample for it, so the lockstep does
// not wait on the inspector. Discovery (participants with their identity,
// readers and writers with their QoS) comes from Cyclone's built-in topics.
// Samples are taken as serialized data (their size is what bw reports) and
// decoded with the swarm's own checks (dds/dds_topics.h): a sample that
// fails them is handed on with the reason, not dropped.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/gossip.h"
#include "core/inspected.h"
#include "core/sample_source.h"
#include "dds/dds_config.h"

namespace swarm::dds {

struct InspectDef {
  uint32_t domain = 0;              // the swarm's domain: body D, radio D+1
  NetworkDef net;
  std::vector<std::string> topics;  // read these; empty: discovery only
  bool keep_cdr = false;            // fill InspectedSample::cdr (to record)
  // Reliable readers on the body (a replay's or a recording's readers may
  // want every sample; on a live swarm a slow reliable reader slows the
  // writers it has matched, so the default stays best-effort).
  bool reliable = false;
  // Gossip read: that to robots 0 .. gossip_receivers - 1 only (each
  // reader of gossip costs its senders a send of every message to it; 0:
  // every robot's).
  uint32_t gossip_receivers = 0;
  // The swarm's robots address gossip in this many groups (robot_node
  // --gossip-groups; by default the newscast cache size); the
  // robots' own partitions (--gossip-writers all) are read as well.
  uint32_t gossip_groups = kDefaultCacheSize;
};

class DdsInspector : public SampleSource {
 public:
  // Throws DdsError (e.g. a bad configuration).
  explicit DdsInspector(const InspectDef& def);
  ~DdsInspector() override;
  DdsInspector(const DdsInspector&) = delete;
  DdsInspector& operator=(const DdsInspector&) = delete;

  // Participants alive now on both domains, ourselves excluded.
  std::vector<ParticipantInfo> participants() override;
  // Readers and writers alive now on both domains, ours excluded.
  std::vector<EndpointInfo> endpoints() override;
  // Starts or stops reading one of InspectDef::topics (all start on):
  // while stopped, its reader is gone and the swarm sends it nothing.
  // False for a topic not in InspectDef::topics.
  bool listen(const std::string& topic, bool on) override;
  // Waits up to `timeout_ns` for samples, then hands each one to `f`.
  // Returns how many.
  int poll(int64_t timeout_ns, const std::function<void(const InspectedSample&)>& f) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarm::dds
