// The Cyclone XML each role is given (dds/dds_config.h).
#include "dds/dds_config.h"

#include <dds/dds.h>
#include <gtest/gtest.h>

#include <string>

#include "util/file_io.h"

namespace swarm::dds {
namespace {

TEST(DdsConfigTest, LoopbackConfigHasUnicastDiscoveryAndEnoughParticipantIndices) {
  const std::string xml = domain_config(7, NetworkDef{}, 300);
  EXPECT_NE(xml.find("<Domain id=\"7\">"), std::string::npos);
  EXPECT_NE(xml.find("<AllowMulticast>false</AllowMulticast>"), std::string::npos);
  EXPECT_NE(xml.find("<MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>"), std::string::npos);
  EXPECT_NE(xml.find("<XmitLossiness>300</XmitLossiness>"), std::string::npos);
  EXPECT_EQ(domain_config(7, NetworkDef{}).find("XmitLossiness"), std::string::npos);
}

TEST(DdsConfigTest, RadioHasOneReceiveThreadItsLossAndItsDatagramSize) {
  const std::string radio = domain_config(7, radio_network(NetworkDef{}), 300);
  EXPECT_NE(radio.find(",<CycloneDDS><Domain id=\"7\"><General><FragmentSize>62000B</FragmentSize>"
                       "<MaxMessageSize>64000B</MaxMessageSize></General>"
                       "<Internal><MultipleReceiveThreads>false</MultipleReceiveThreads>"
                       "<HeartbeatInterval>1 s</HeartbeatInterval>"
                       "<SocketReceiveBufferSize max=\"16MiB\"/>"
                       "<Test><XmitLossiness>300</XmitLossiness></Test></Internal>"),
            std::string::npos);
  EXPECT_EQ(radio.find("SharedMemory"), std::string::npos);
  // The body has no role settings: one source only.
  EXPECT_EQ(domain_config(7, NetworkDef{}).find(','), std::string::npos);
}

// The radio's groups over multicast: discovery by multicast, data unicast.
TEST(DdsConfigTest, ARoleMayAllowMulticastForDiscoveryOnly) {
  NetworkDef net = radio_network(NetworkDef{});
  net.multicast = true;
  net.role_allow_multicast = "spdp";
  const std::string xml = domain_config(7, net);
  const size_t role = xml.find(",<CycloneDDS>");
  ASSERT_NE(role, std::string::npos);
  EXPECT_NE(xml.find("<AllowMulticast>true</AllowMulticast>"), std::string::npos);
  EXPECT_NE(xml.find("<General><AllowMulticast>spdp</AllowMulticast>", role), std::string::npos);
  // No numbered ports with multicast: any number of participants.
  EXPECT_NE(xml.find("<ParticipantIndex>none</ParticipantIndex>"), std::string::npos);
  EXPECT_EQ(xml.find("MaxAutoParticipantIndex"), std::string::npos);
}

TEST(DdsConfigTest, AGivenFileKeepsTheRadiosSettingsAndLosesItsSharedMemory) {
  NetworkDef given;
  given.config_xml = "<?xml version=\"1.0\"?><!-- a, b --><CycloneDDS><Domain id=\"any\">"
                     "<SharedMemory><Enable>true</Enable></SharedMemory></Domain></CycloneDDS>";
  EXPECT_EQ(domain_config(7, given), given.config_xml);
  const std::string radio = domain_config(7, radio_network(given), 300);
  EXPECT_EQ(radio.rfind(given.config_xml, 0), 0u);
  EXPECT_NE(radio.find("<FragmentSize>62000B</FragmentSize>"), std::string::npos);
  EXPECT_NE(radio.find("<SharedMemory><Enable>false</Enable></SharedMemory>"), std::string::npos);
}

TEST(DdsConfigTest, CycloneAcceptsTheLayeredConfigurations) {
  // Cyclone parses both sources (an unknown element or a clash fails here).
  NetworkDef given;
  given.config_xml = "<?xml version=\"1.0\"?><!-- a, b --><CycloneDDS><Domain id=\"any\">"
                     "<General><FragmentSize>4000B</FragmentSize></General></Domain></CycloneDDS>";
  NetworkDef loopback, lan;
  ASSERT_TRUE(util::read_file(SWARM_LAUNCH_DIR "/cyclonedds-loopback.xml", &loopback.config_xml));
  ASSERT_TRUE(util::read_file(SWARM_LAUNCH_DIR "/cyclonedds-lan.xml", &lan.config_xml));
  NetworkDef multicast;
  multicast.multicast = true;
  for (const NetworkDef& net : {radio_network(NetworkDef{}), radio_network(given), NetworkDef{},
                                loopback, radio_network(loopback), lan, radio_network(lan),
                                multicast, radio_network(multicast)}) {
    const std::string xml = domain_config(157, net, 100);
    const dds_entity_t d = dds_create_domain(157, xml.c_str());
    ASSERT_GT(d, 0) << xml;
    EXPECT_EQ(dds_delete(d), DDS_RETCODE_OK);
  }
}

}  // namespace
}  // namespace swarm::dds
