#pragma once
// The swarm's topics as swarm_inspect knows them (issue 15): each name with
// its wire type and the domain it travels on (the body D, or the radio D+1
// for gossip), and the decoding of one serialized sample into an
// InspectedSample with the swarm's own checks (dds/dds_convert.h). A sample
// that fails them keeps the reason and no message: it is shown, not dropped.
// The inspector's readers (dds/dds_inspector.h) and the replay's writers
// (dds/dds_replayer.h) are made from this table.

#include <dds/dds.h>

#include <string>
#include <vector>

#include "core/inspected.h"
#include "dds/dds_entities.h"

struct ddsi_serdata;
struct ddsi_sertype;

namespace swarm::dds {

struct TopicDef {
  const char* name;
  const dds_topic_descriptor_t* desc;
  bool radio;  // on the radio's domain (D+1), else the body's (D)
  bool spoken;  // a robot's, in its speaker's partition (core/run_partition.h)
};

// In the order the inspector lists them.
const std::vector<TopicDef>& topic_defs();
// The same, names only.
const std::vector<std::string>& swarm_topics();
bool is_radio_topic(const std::string& topic);
// Throws std::invalid_argument for a topic not of the swarm.
const TopicDef* find_topic(const std::string& name);

// The serialized type of `td`'s topic on `participant`, to make and read
// serialized samples with: the public API hands none out, so a sample
// written to a reader of our own, on a probe topic of the same type that
// nobody else reads, brings it back. `probe_topic` (the caller keeps it)
// holds the type for as long as it lives. Throws DdsError.
const ddsi_sertype* sertype_of(const Entity& participant, const TopicDef& td, Entity* probe_topic);

// Sets out->message from `sd`, a serialized sample of `topic`, or out->why
// when it does not decode or fails the swarm's checks.
void decode_sample(const TopicDef& topic, const ddsi_serdata* sd, InspectedSample* out);

}  // namespace swarm::dds
