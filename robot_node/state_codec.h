#pragma once
// The robot's plain structs <-> their protobuf states (idl/robot_state.proto,
// idl/checkpoint.proto): genomes (the robot's and newscast's save/restore),
// cache items (newscast's cache, and the items of gossip messages), gossip
// messages (the one-process runner's checkpoint of gossip in flight) and
// evaluation reports (the robot process's checkpoint of its last one).
// These are the messages' protobuf codecs; dds/dds_convert.h lists every
// codec of each message. Loading checks nothing: Robot::restore and
// Newscast::restore validate what they restore.

#include "checkpoint.pb.h"
#include "core/gossip.h"
#include "core/messages.h"
#include "robot_state.pb.h"

namespace swarm::robot {

void save_genome(const GenomeRecord& g, proto::GenomeState* out);
GenomeRecord load_genome(const proto::GenomeState& in);

void save_item(const CacheItem& c, proto::CacheItemState* out);
CacheItem load_item(const proto::CacheItemState& in);

void save_message(const GossipMessage& m, proto::GossipMessageState* out);
GossipMessage load_message(const proto::GossipMessageState& in);

void save_report(const EvaluationReport& r, proto::EvaluationReportState* out);
EvaluationReport load_report(const proto::EvaluationReportState& in);

}  // namespace swarm::robot
