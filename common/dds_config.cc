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
  xml += "</Discovery>";
  if (net.single_receive_thread || xmit_loss_permille > 0) {
    // One Internal element: the loss test setting and the thread setting share it.
    xml += "<Internal>";
    if (net.single_receive_thread) xml += "<MultipleReceiveThreads>false</MultipleReceiveThreads>";
    if (xmit_loss_permille > 0) {
      xml += "<Test><XmitLossiness>" + std::to_string(xmit_loss_permille) + "</XmitLossiness></Test>";
    }
    xml += "</Internal>";
  }
  xml += "</Domain></CycloneDDS>";
  return xml;
}

NetworkDef radio_network(NetworkDef body) {
  body.fragment_size = "62000B";
  body.max_message_size = "64000B";
  body.single_receive_thread = true;
  // Shared memory is for the body only: the radio's loss is injected on the
  // network path, and N x (N-1) gossip writers exhaust iceoryx's publisher
  // ports (512 by default; 50 robots make 2,450).
  const auto from = body.config_xml.find("<SharedMemory>");
  const auto to = body.config_xml.find("</SharedMemory>");
  if (from != std::string::npos && to != std::string::npos && to > from) {
    body.config_xml.erase(from, to + std::string("</SharedMemory>").size() - from);
  }
  return body;
}

}  // namespace swarm::dds
