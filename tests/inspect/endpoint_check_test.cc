#include "inspect/endpoint_check.h"

#include <gtest/gtest.h>

namespace swarm::inspect {
namespace {

Endpoint ep(const std::string& id, bool writer, bool reliable, std::vector<std::string> parts = {},
            const std::string& type = "T") {
  return Endpoint{id, writer, "t", type, reliable, false, std::move(parts), false};
}

TEST(EndpointCheckTest, PartitionsMeetByNameOrWildcard) {
  EXPECT_TRUE(partitions_meet({}, {}));
  EXPECT_TRUE(partitions_meet({"robot.3"}, {"robot.*"}));
  EXPECT_TRUE(partitions_meet({"robot.*"}, {"robot.3"}));
  EXPECT_FALSE(partitions_meet({"robot.3"}, {"robot.4"}));
  EXPECT_FALSE(partitions_meet({"robot.3"}, {}));
}

TEST(EndpointCheckTest, AMatchedWriterIsFine) {
  EXPECT_TRUE(check_endpoints({ep("w", true, true), ep("r", false, true)}).empty());
  // A best-effort reader takes from a reliable writer.
  EXPECT_TRUE(check_endpoints({ep("w", true, true), ep("r", false, false)}).empty());
}

TEST(EndpointCheckTest, WritersWithoutReadersAndQosMismatchesAreFlagged) {
  auto p = check_endpoints({ep("w", true, true, {"robot.1"}), ep("r", false, true, {"robot.2"})});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].kind, "no reader");
  p = check_endpoints({ep("w", true, false), ep("r", false, true)});
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].kind, "qos mismatch");
  EXPECT_EQ(p[0].reader, "r");
  EXPECT_EQ(p[1].kind, "no reader");
  p = check_endpoints({ep("w", true, true), ep("r", false, true, {}, "U")});
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NE(p[0].why.find("type T written, U read"), std::string::npos);
}

TEST(EndpointCheckTest, AWriterForWatchersNeedsNoReader) {
  Endpoint w = ep("w", true, true);
  w.for_watchers = true;
  EXPECT_TRUE(check_endpoints({w}).empty());
}

TEST(EndpointCheckTest, OnlyTheInspectorsReaderIsNoMatch) {
  Endpoint ours = ep("i", false, false);
  ours.ours = true;
  const auto p = check_endpoints({ep("w", true, true), ours});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].kind, "no reader");
}

}  // namespace
}  // namespace swarm::inspect
