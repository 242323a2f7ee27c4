#pragma once
// The robot's plain structs <-> their protobuf states (idl/robot_state.proto,
// idl/checkpoint.proto): genomes (the robot's and newscast's save/restore),
// gossip messages (the one-process runner's checkpoint of gossip in flight)
// and evaluation reports (the robot process's checkpoint of its last one).

#include "checkpoint.pb.h"
#include "core/gossip.h"
#include "core/messages.h"
#include "robot_state.pb.h"

namespace swarm::robot {

void save_genome(const GenomeRecord& g, proto::GenomeState* out);
GenomeRecord load_genome(const proto::GenomeState& in);

void save_message(const GossipMessage& m, proto::GossipMessageState* out);
GossipMessage load_message(const proto::GossipMessageState& in);

void save_report(const EvaluationReport& r, proto::EvaluationReportState* out);
EvaluationReport load_report(const proto::EvaluationReportState& in);

}  // namespace swarm::robot
