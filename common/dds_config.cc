#include "common/dds_config.h"

namespace swarm::dds {

std::string domain_config(uint32_t id, const NetworkDef& net, int xmit_loss_permille) {
  const std::string loss =
      xmit_loss_permille > 0
          ? "<Internal><Test><XmitLossiness>" + std::to_string(xmit_loss_permille) +
                "</XmitLossiness></Test></Internal>"
          : "";
  if (!net.config_xml.empty()) {
    // A given configuration: inject the loss into its first Domain element.
    std::string xml = net.config_xml;
    if (!loss.empty()) {
      const auto end = xml.find("</Domain>");
      if (end != std::string::npos) xml.insert(end, loss);
    }
    return xml;
  }
  std::string xml = "<CycloneDDS><Domain id=\"" + std::to_string(id) + "\"><General>";
  if (!net.interface.empty()) {
    xml += "<Interfaces><NetworkInterface name=\"" + net.interface + "\"/></Interfaces>";
  }
  xml += std::string("<AllowMulticast>") + (net.multicast ? "true" : "false") + "</AllowMulticast>";
  xml += "<FragmentSize>" + net.fragment_size + "</FragmentSize>";
  if (!net.max_message_size.empty()) {
    xml += "<MaxMessageSize>" + net.max_message_size + "</MaxMessageSize>";
  }
  xml += "</General>";
  xml += "<Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>" +
         std::to_string(net.max_participant_index) + "</MaxAutoParticipantIndex>";
  if (!net.multicast) xml += "<Peers><Peer address=\"localhost\"/></Peers>";
  xml += "</Discovery>" + loss + "</Domain></CycloneDDS>";
  return xml;
}

NetworkDef radio_network(NetworkDef body) {
  body.fragment_size = "62000B";
  body.max_message_size = "64000B";
  return body;
}

}  // namespace swarm::dds
