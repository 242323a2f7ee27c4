#include "core/identity.h"

#include <gtest/gtest.h>

namespace swarm {
namespace {

TEST(IdentityTest, RoundTripsAndCleansSeparators) {
  Identity id{"robot", 3, "host;1", 42, "robot=node"};
  const std::string s = format_identity(id);
  EXPECT_EQ(s, "swarm;role=robot;robot=3;host=host_1;pid=42;process=robot_node");
  Identity back;
  ASSERT_TRUE(parse_identity(s, &back));
  EXPECT_EQ(back.role, "robot");
  EXPECT_EQ(back.robot, 3);
  EXPECT_EQ(back.host, "host_1");
  EXPECT_EQ(back.pid, 42);
}

TEST(IdentityTest, ForeignOrBrokenUserDataIsNotASwarmIdentity) {
  Identity id;
  EXPECT_FALSE(parse_identity("", &id));
  EXPECT_FALSE(parse_identity("ros2 node", &id));
  EXPECT_FALSE(parse_identity("swarm;pid=1", &id));           // no role
  EXPECT_FALSE(parse_identity("swarm;role=robot;robot=x", &id));
  ASSERT_TRUE(parse_identity("swarm;role=world;extra=1", &id));  // unknown fields ignored
  EXPECT_EQ(id.robot, -1);
}

TEST(IdentityTest, ThisProcessKnowsItsPid) {
  const Identity id = this_process("monitor");
  EXPECT_GT(id.pid, 0);
  EXPECT_FALSE(id.process.empty());
}

}  // namespace
}  // namespace swarm
