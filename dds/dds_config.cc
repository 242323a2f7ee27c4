#include "dds/dds_config.h"

#include <filesystem>

namespace swarm::dds {
namespace {

std::string element(const std::string& name, const std::string& value) {
  return "<" + name + ">" + value + "</" + name + ">";
}

std::string built_in_base(uint32_t id, const NetworkDef& net) {
  std::string xml = "<CycloneDDS><Domain id=\"" + std::to_string(id) + "\"><General>";
  if (!net.interface.empty()) {
    // Cyclone does not multicast on a loopback interface unless told to.
    xml += "<Interfaces><NetworkInterface name=\"" + net.interface + "\"" +
           (net.multicast ? " multicast=\"true\"" : "") + "/></Interfaces>";
  }
  xml += element("AllowMulticast", net.multicast ? "true" : "false");
  xml += element("FragmentSize", net.fragment_size);
  xml += "</General><Discovery>";
  if (net.multicast) {
    // Discovery by multicast needs no numbered ports: any number of
    // participants (a swarm of 200 robots needs more than 250 ports).
    xml += element("ParticipantIndex", "none");
  } else {
    xml += element("ParticipantIndex", "auto");
    xml += element("MaxAutoParticipantIndex", std::to_string(net.max_participant_index));
    xml += "<Peers><Peer address=\"localhost\"/></Peers>";
  }
  if (!net.lease_duration.empty()) xml += element("LeaseDuration", net.lease_duration);
  if (!net.spdp_interval.empty()) xml += element("SPDPInterval", net.spdp_interval);
  xml += "</Discovery></Domain></CycloneDDS>";
  return xml;
}

}  // namespace

std::string domain_config(uint32_t id, const NetworkDef& net, int xmit_loss_permille) {
  std::string role;
  if (!net.role_fragment_size.empty() || !net.role_max_message_size.empty() ||
      !net.role_allow_multicast.empty()) {
    role += "<General>";
    if (!net.role_allow_multicast.empty()) role += element("AllowMulticast", net.role_allow_multicast);
    if (!net.role_fragment_size.empty()) role += element("FragmentSize", net.role_fragment_size);
    if (!net.role_max_message_size.empty()) {
      role += element("MaxMessageSize", net.role_max_message_size);
    }
    role += "</General>";
  }
  if (net.single_receive_thread || !net.role_receive_buffer.empty() ||
      !net.role_heartbeat_interval.empty() || xmit_loss_permille > 0) {
    role += "<Internal>";
    if (net.single_receive_thread) role += element("MultipleReceiveThreads", "false");
    if (!net.role_heartbeat_interval.empty()) {
      role += element("HeartbeatInterval", net.role_heartbeat_interval);
    }
    if (!net.role_receive_buffer.empty()) {
      // "max" is what is asked for; any smaller size the kernel grants will do.
      role += "<SocketReceiveBufferSize max=\"" + net.role_receive_buffer + "\"/>";
    }
    if (xmit_loss_permille > 0) {
      role += "<Test>" + element("XmitLossiness", std::to_string(xmit_loss_permille)) + "</Test>";
    }
    role += "</Internal>";
  }
  // Only where the base asks for it: a libddsc built without iceoryx does
  // not know the element.
  if (net.no_shared_memory && net.config_xml.find("<SharedMemory") != std::string::npos) {
    role += "<SharedMemory><Enable>false</Enable></SharedMemory>";
  }

  std::string xml = net.config_xml.empty() ? built_in_base(id, net) : net.config_xml;
  // A second source: Cyclone reads it after the base and lets it override.
  if (!role.empty()) {
    xml += ",<CycloneDDS><Domain id=\"" + std::to_string(id) + "\">" + role + "</Domain></CycloneDDS>";
  }
  return xml;
}

NetworkDef radio_network(NetworkDef body) {
  body.role_fragment_size = "62000B";
  body.role_max_message_size = "64000B";
  body.single_receive_thread = true;
  body.role_receive_buffer = "16MiB";
  // A reliable writer with data not yet acknowledged by every reader sends
  // a heartbeat each interval, and each reader answers; the radio's only
  // reliable writers are discovery's (gossip is best-effort). At start the
  // discovery writers of 50 participants hold the 1,000 gossip writers'
  // announcements for 49 peers each: at Cyclone's 100 ms, that chatter is a
  // quarter of the start-up (docs/distributed.md, "Network
  // configuration"). New data still goes out at once; a lost announcement
  // waits up to 1 s for its repair.
  body.role_heartbeat_interval = "1 s";
  body.no_shared_memory = true;
  return body;
}

namespace {

// Where this machine's Cyclone keeps its security plugins (CMake finds
// them; Debian puts them in a folder of their own).
std::string plugin(const char* name) {
  return std::string(SWARM_DDS_SECURITY_DIR) + "/libdds_security_" + name + ".so";
}

std::string file_uri(const std::string& path) {
  std::error_code ec;
  const auto abs = std::filesystem::absolute(path, ec);
  return "file:" + (ec ? path : abs.string());
}

}  // namespace

std::string check_security(const NetworkDef::Security& s) {
  if (s.dir.empty()) return "";
  if (std::string(SWARM_DDS_SECURITY_DIR).empty() || !std::filesystem::exists(plugin("auth"))) {
    return "this Cyclone DDS has no security plugins (libdds_security_auth.so not found at build time)";
  }
  for (const std::string& f : std::vector<std::string>{"ca.pem", "governance.p7s", "permissions.p7s", s.identity + ".cert.pem",
                              s.identity + ".key.pem"}) {
    if (!std::filesystem::is_regular_file(s.dir + "/" + f)) {
      return s.dir + "/" + f + ": missing (make the folder with launch/make_security.sh)";
    }
  }
  return "";
}

std::vector<std::pair<std::string, std::string>> security_properties(const NetworkDef::Security& s) {
  if (s.dir.empty()) return {};
  const std::string d = s.dir + "/";
  return {
      {"dds.sec.auth.library.path", plugin("auth")},
      {"dds.sec.auth.library.init", "init_authentication"},
      {"dds.sec.auth.library.finalize", "finalize_authentication"},
      {"dds.sec.crypto.library.path", plugin("crypto")},
      {"dds.sec.crypto.library.init", "init_crypto"},
      {"dds.sec.crypto.library.finalize", "finalize_crypto"},
      {"dds.sec.access.library.path", plugin("ac")},
      {"dds.sec.access.library.init", "init_access_control"},
      {"dds.sec.access.library.finalize", "finalize_access_control"},
      {"dds.sec.auth.identity_ca", file_uri(d + "ca.pem")},
      {"dds.sec.auth.identity_certificate", file_uri(d + s.identity + ".cert.pem")},
      {"dds.sec.auth.private_key", file_uri(d + s.identity + ".key.pem")},
      {"dds.sec.access.permissions_ca", file_uri(d + "ca.pem")},
      {"dds.sec.access.governance", file_uri(d + "governance.p7s")},
      {"dds.sec.access.permissions", file_uri(d + "permissions.p7s")},
  };
}

}  // namespace swarm::dds
