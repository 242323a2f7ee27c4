// The messages' protobuf codecs (robot_node/state_codec.h): an evaluation
// report (a robot process's checkpoint of its last one) and a gossip
// message with its items and genomes (the one-process checkpoint's messages
// in flight; items and genomes are also newscast's and the robot's state)
// come back from the bytes of a checkpoint with every field, and saving
// writes every field of the .proto.
#include <gtest/gtest.h>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>

#include <string>

#include "robot_node/state_codec.h"
#include "tests/filled_messages.h"

namespace swarm::robot {
namespace {

using swarm::test::expect_same;
using swarm::test::filled_genome;
using swarm::test::filled_gossip;
using swarm::test::filled_report;

// Every field of `m`, and of the messages in it, holds something: a .proto
// field its save function forgets stays at its default (proto3 has no
// presence for scalars, so "set" means "not the default"). The filled
// messages have no field at its default, so nothing here may be either.
void expect_every_field_set(const google::protobuf::Message& m, const std::string& where) {
  const google::protobuf::Descriptor* d = m.GetDescriptor();
  const google::protobuf::Reflection* r = m.GetReflection();
  for (int i = 0; i < d->field_count(); ++i) {
    const google::protobuf::FieldDescriptor* f = d->field(i);
    const std::string at = where + "." + f->name();
    if (f->is_repeated()) {
      EXPECT_GT(r->FieldSize(m, f), 0) << at << " is never written";
      if (f->type() == google::protobuf::FieldDescriptor::TYPE_MESSAGE) {
        for (int k = 0; k < r->FieldSize(m, f); ++k) {
          expect_every_field_set(r->GetRepeatedMessage(m, f, k), at + "." + std::to_string(k));
        }
      }
    } else {
      EXPECT_TRUE(r->HasField(m, f)) << at << " is never written";
      if (f->type() == google::protobuf::FieldDescriptor::TYPE_MESSAGE && r->HasField(m, f)) {
        expect_every_field_set(r->GetMessage(m, f), at);
      }
    }
  }
}

// Through the bytes, as a checkpoint file holds them.
template <class P>
P through_bytes(const P& saved) {
  std::string bytes;
  EXPECT_TRUE(saved.SerializeToString(&bytes));
  P parsed;
  EXPECT_TRUE(parsed.ParseFromString(bytes));
  return parsed;
}

TEST(StateCodecTest, SavingAReportWritesEveryField) {
  proto::EvaluationReportState s;
  save_report(filled_report(), &s);
  expect_every_field_set(s, "EvaluationReportState");
}

TEST(StateCodecTest, AReportComesBackFromTheCheckpointWithEveryField) {
  proto::EvaluationReportState s;
  save_report(filled_report(), &s);
  expect_same(load_report(through_bytes(s)), filled_report());
}

TEST(StateCodecTest, SavingAGossipMessageWritesEveryFieldOfItsItemsAndGenomes) {
  proto::GossipMessageState s;
  save_message(filled_gossip(), &s);
  expect_every_field_set(s, "GossipMessageState");
}

TEST(StateCodecTest, AGossipMessageComesBackFromTheCheckpointWithEveryField) {
  proto::GossipMessageState s;
  save_message(filled_gossip(), &s);
  expect_same(load_message(through_bytes(s)), filled_gossip());
}

TEST(StateCodecTest, ACacheItemComesBackWithEveryField) {
  const CacheItem item = filled_gossip().items[0];
  proto::CacheItemState s;
  save_item(item, &s);
  expect_every_field_set(s, "CacheItemState");
  expect_same(load_item(through_bytes(s)), item);
}

TEST(StateCodecTest, AGenomeComesBackWithEveryField) {
  proto::GenomeState s;
  save_genome(filled_genome(5), &s);
  expect_every_field_set(s, "GenomeState");
  expect_same(load_genome(through_bytes(s)), filled_genome(5));
}

}  // namespace
}  // namespace swarm::robot
