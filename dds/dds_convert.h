#pragma once
// Plain C++ messages <-> the DDS wire types of idl/swarm_dds.idl, one
// header per message; this one includes them all. Only the DDS edge uses
// them. Decoding a received sample is where untrusted data enters: each
// from_wire checks shapes and ranges and returns "" or the reason the sample
// is dropped (the caller counts and logs it).
//
// Where each message's codecs live (the layering keeps protobuf and JSON out
// of dds/, and Cyclone out of robot_node/ and inspect/):
//
//   message           plain (core/)         wire (dds/)       protobuf (robot_node/state_codec)  JSON (inspect/sample_json)
//   Frame             messages.h            wire_frame        -                                  to_json(Frame)
//   MotorCommand      messages.h            wire_motor        -                                  to_json(MotorCommand)
//   EvaluationReport  messages.h            wire_report       save_report / load_report          to_json(EvaluationReport)
//   WorldStatus       messages.h            wire_status       -                                  to_json(WorldStatus)
//   LockstepWindow    messages.h            wire_lockstep     -                                  to_json(LockstepWindow)
//   RobotStats        messages.h, link_stats.h (LinkCount), fault_counters.h
//                                           wire_stats        -                                  to_json(RobotStats)
//   GossipMessage     gossip.h              wire_gossip       save_message / load_message,       gossip_json
//                                                             save_item, save_genome (+ loads)
//   JoinSample        inspected.h           wire_join         -                                  join_json
//
// Adding a field to a message: the plain struct, idl/swarm_dds.idl, both
// directions of its wire_*.cc (with a check in from_wire if a value can be
// hostile), the .proto and both state_codec functions if it is stored, and
// sample_json.cc. Then the test fillers in tests/filled_messages.h (and the
// wire tests' field counts): their static_asserts fail the build until the
// new field is filled, and the round-trip tests (tests/dds/wire_*_test.cc,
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
