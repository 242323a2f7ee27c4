#pragma once
// Plain C++ messages <-> the DDS wire types of idl/swarm_dds.idl, one
// header per message; this one includes them all. Only the DDS edge uses
// them. Decoding a received sample is where untrusted data enters: each
// from_wire checks shapes and ranges and returns "" or the reason the sample
// is dropped (the caller counts and logs it).
//
// Where each message's codecs live (the layering keeps protobuf and JSON out
// of dds/, and Cyclone out of robot_node/ and inspect/). Plain structs are in
// core/; protobuf in robot_node/state_codec.h; JSON in inspect/sample_json.h.
//
//   message (core/)                  wire (dds/)    protobuf                   JSON
//   Frame (messages.h)               wire_frame     -                          to_json
//   MotorCommand (messages.h)        wire_motor     -                          to_json
//   EvaluationReport (messages.h)    wire_report    save_report, load_report   to_json
//   WorldStatus (messages.h)         wire_status    -                          to_json
//   LockstepWindow (messages.h)      wire_lockstep  -                          to_json
//   RobotStats (messages.h), with    wire_stats     -                          to_json
//     LinkCount (link_stats.h) and FaultCounters (fault_counters.h)
//   GossipMessage (gossip.h), with   wire_gossip    save_message, save_item,   gossip_json
//     CacheItem and GenomeRecord                    save_genome (and loads)
//   JoinSample (inspected.h)         wire_join      -                          join_json
//   ArenaView (arena_view.h), with   wire_view      view file (not yet)        to_json
//     ArenaShape and BodyInView (MindInView travels in RobotStats)
//
// Adding a field to a message: its plain struct; idl/swarm_dds.idl; both
// directions of its wire_*.cc (and a check in from_wire if a hostile value
// could hurt); if it is stored, its message in idl/checkpoint.proto or
// idl/robot_state.proto and both state_codec functions; sample_json.cc.
// (monitor/run_outputs.cc writes some report fields to evaluations.csv: a new
// column there is a choice, not a codec.) Then the tests: the fillers in
// tests/filled_messages.h and the wire tests' field counts stop the build
// until the new field is filled, and the round trips (tests/dds/wire_*_test.cc,
// tests/robot_node/state_codec_test.cc, tests/inspect/sample_json_fields_test.cc)
// fail for every codec that forgets it.

#include "dds/wire_frame.h"
#include "dds/wire_gossip.h"
#include "dds/wire_join.h"
#include "dds/wire_lockstep.h"
#include "dds/wire_motor.h"
#include "dds/wire_report.h"
#include "dds/wire_stats.h"
#include "dds/wire_status.h"
#include "dds/wire_view.h"
