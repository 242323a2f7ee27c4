#include "dds/network_flags.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

namespace swarm::dds {
namespace {

util::Flags parsed(std::vector<const char*> args) {
  util::Flags f(util::flag_names({network_flag_names(), {"gossip-writers", "gossip-groups", "max-gossip-writers"}}),
                network_bool_flag_names());
  args.insert(args.begin(), "prog");
  EXPECT_EQ(f.parse(static_cast<int>(args.size()), args.data()), "");
  return f;
}

TEST(NetworkFlagsTest, TheDomainIsAWholeNumberUpTo229OrSwarmDomain) {
  ::unsetenv("SWARM_DOMAIN");
  uint32_t d = 99;
  NetworkDef net;
  EXPECT_EQ(load_network_flags(parsed({}), &d, &net), "");
  EXPECT_EQ(d, 0u);
  EXPECT_EQ(load_network_flags(parsed({"--domain", "229"}), &d, &net), "");
  EXPECT_EQ(d, 229u);
  EXPECT_EQ(load_network_flags(parsed({"--domain", "230"}), &d, &net),
            "--domain must be a whole number in [0, 229], got '230'");
  EXPECT_NE(load_network_flags(parsed({"--domain", "-1"}), &d, &net), "");
  ::setenv("SWARM_DOMAIN", "42", 1);
  EXPECT_EQ(load_network_flags(parsed({}), &d, &net), "");
  EXPECT_EQ(d, 42u);
  EXPECT_EQ(load_network_flags(parsed({"--domain", "7"}), &d, &net), "");
  EXPECT_EQ(d, 7u);  // the flag wins
  ::unsetenv("SWARM_DOMAIN");
}

TEST(NetworkFlagsTest, MulticastAndAConfigurationFileAreOneOrTheOther) {
  uint32_t d = 0;
  NetworkDef net;
  EXPECT_EQ(load_network_flags(parsed({"--multicast"}), &d, &net), "");
  EXPECT_TRUE(net.multicast);
  EXPECT_NE(load_network_flags(parsed({"--multicast", "--dds-config", "x.xml"}), &d, &net).find("--multicast changes"),
            std::string::npos);
  EXPECT_EQ(load_network_flags(parsed({"--dds-config", "/nonexistent/c.xml"}), &d, &net),
            "--dds-config /nonexistent/c.xml: no such file");
}

// Issue 33: /dev/zero as a configuration was read until memory ran out.
TEST(NetworkFlagsTest, AConfigurationMustBeARegularFileOfBoundedSize) {
  uint32_t d = 0;
  NetworkDef net;
  EXPECT_EQ(load_network_flags(parsed({"--dds-config", "/dev/zero"}), &d, &net),
            "--dds-config /dev/zero: is not a regular file (a device, pipe or socket?)");
  EXPECT_EQ(load_network_flags(parsed({"--dds-config", "/"}), &d, &net),
            "--dds-config /: is a folder, not a Cyclone configuration");
}

// Issue 33: a run's name, from the flag or $SWARM_RUN, refused with the
// flag and the value when a partition could not carry it.
TEST(NetworkFlagsTest, TheRunComesFromTheFlagOrSwarmRunAndMustBePlain) {
  uint32_t d = 0;
  NetworkDef net;
  EXPECT_EQ(load_network_flags(parsed({}), &d, &net), "");
  EXPECT_EQ(net.run, "");
  ::setenv("SWARM_RUN", "from-env", 1);
  EXPECT_EQ(load_network_flags(parsed({}), &d, &net), "");
  EXPECT_EQ(net.run, "from-env");
  EXPECT_EQ(load_network_flags(parsed({"--run", "from_flag"}), &d, &net), "");
  EXPECT_EQ(net.run, "from_flag");
  ::unsetenv("SWARM_RUN");
  EXPECT_EQ(load_network_flags(parsed({"--run", "a*"}), &d, &net),
            "--run 'a*' may hold only letters, digits, '_' and '-'");
}

TEST(NetworkFlagsTest, SecurityComesFromTheFlagOrSwarmSecure) {
  uint32_t d = 0;
  NetworkDef net;
  ::setenv("SWARM_SECURE", "/from/env", 1);
  EXPECT_EQ(load_network_flags(parsed({}), &d, &net), "");
  EXPECT_EQ(net.security.dir, "/from/env");
  EXPECT_EQ(load_network_flags(parsed({"--secure", "/from/flag"}), &d, &net), "");
  EXPECT_EQ(net.security.dir, "/from/flag");
  ::unsetenv("SWARM_SECURE");
  // A folder without certificates is refused, naming what is missing.
  std::ostringstream err;
  EXPECT_FALSE(set_security_identity("prog", "world", &net, err));
  EXPECT_EQ(err.str().rfind("prog: --secure: ", 0), 0u) << err.str();
  // No security: nothing to present, nothing said.
  NetworkDef plain;
  std::ostringstream quiet;
  EXPECT_TRUE(set_security_identity("prog", "world", &plain, quiet));
  EXPECT_EQ(quiet.str(), "");
}

// 2 ports a participant within 250: N robots + world + monitor + an
// inspector and room to spare must fit under MaxAutoParticipantIndex.
TEST(NetworkFlagsTest, AUnicastSwarmOnOneHostHoldsAtMost115Robots) {
  NetworkDef net;
  EXPECT_EQ(check_unicast_capacity(115, net), "");
  EXPECT_NE(check_unicast_capacity(116, net).find("holds at most 115 robots"), std::string::npos);
  net.multicast = true;
  EXPECT_EQ(check_unicast_capacity(400, net), "");
  NetworkDef own;
  own.config_xml = "<CycloneDDS/>";  // the user's file decides
  EXPECT_EQ(check_unicast_capacity(400, own), "");
}

TEST(NetworkFlagsTest, GossipIsAddressedInGroupsOfTheCacheSizeByDefault) {
  GossipAddressing a;
  EXPECT_EQ(parse_gossip_flags(parsed({}), 50, 20, &a), "");
  EXPECT_EQ(a.writers, GossipWriters::kGroups);
  EXPECT_EQ(a.groups, 20u);
  EXPECT_EQ(a.max_writers, 64u);
  EXPECT_EQ(parse_gossip_flags(parsed({"--gossip-writers", "cache"}), 50, 20, &a), "");
  EXPECT_EQ(a.max_writers, 40u);  // 2 x the cache
  EXPECT_EQ(parse_gossip_flags(parsed({"--gossip-groups", "5", "--max-gossip-writers", "9"}), 50, 20, &a), "");
  EXPECT_EQ(a.groups, 5u);
  EXPECT_EQ(a.max_writers, 9u);
  EXPECT_EQ(parse_gossip_flags(parsed({"--gossip-writers", "one"}), 50, 20, &a),
            "--gossip-writers must be all, cache or groups, got 'one'");
  EXPECT_EQ(parse_gossip_flags(parsed({"--gossip-groups", "51"}), 50, 20, &a),
            "--gossip-groups must be in [1, 50], got '51'");
  EXPECT_EQ(parse_gossip_flags(parsed({"--max-gossip-writers", "0"}), 50, 20, &a),
            "--max-gossip-writers must be >= 1, got '0'");
}

}  // namespace
}  // namespace swarm::dds
