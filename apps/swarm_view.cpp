// swarm_view: the arena in a browser (live or replayed) and drawn headless
// (view/command.h has the commands). The live swarm's passive reader is
// made here, and a recording's samples decoded, so that the view library
// holds no DDS.
#include <iostream>
#include <sstream>

#include "dds/cdr_decoder.h"
#include "dds/dds_inspector.h"
#include "dds/network_flags.h"
#include "inspect/recording.h"
#include "view/command.h"

namespace {

std::unique_ptr<swarm::SampleSource> open_swarm(const swarm::util::Flags& flags, uint32_t* domain,
                                                std::string* why) {
  swarm::dds::InspectDef def;
  if (auto e = swarm::dds::load_network_flags(flags, &def.domain, &def.net); !e.empty()) {
    *why = e;
    return nullptr;
  }
  std::ostringstream says;
  if (!swarm::dds::set_security_identity("swarm_view", "inspect", &def.net, says)) {
    *why = says.str();
    return nullptr;
  }
  std::cerr << says.str();
  def.topics = {"swarm_view", "swarm_robot_stats"};
  *domain = def.domain;
  try {
    return std::make_unique<swarm::dds::DdsInspector>(def);
  } catch (const std::exception& e) {
    *why = std::string("cannot read domain ") + std::to_string(def.domain) + ": " + e.what();
    return nullptr;
  }
}

// A recording's samples of the topics the page shows, decoded by Cyclone
// with the swarm's checks; the rest of the recording is passed over.
std::string read_recording(const std::string& path, bool* is_recording,
                           const std::function<void(const swarm::InspectedSample&)>& each) {
  swarm::inspect::RecordReader reader;
  const std::string e = reader.open(path);
  // A recording of another format is still one: its reason is the page's.
  *is_recording = e.empty() || e.find("format '") != std::string::npos;
  if (!e.empty()) return e;
  try {
    const swarm::dds::CdrDecoder decoder({"swarm_view", "swarm_robot_stats"});
    swarm::proto::RecordedSample r;
    std::string why;
    while (reader.next(&r, &why)) {
      swarm::InspectedSample s;
      s.source_ns = r.source_ns();
      s.received_ns = r.received_ns();
      if (decoder.decode(r.topic(), r.cdr(), &s)) each(s);
    }
    return why;
  } catch (const std::exception& x) {
    return path + ": cannot decode its samples: " + x.what();
  }
}

}  // namespace

int main(int argc, char** argv) {
  const swarm::view::LiveReader live{swarm::dds::network_flag_names(), swarm::dds::network_bool_flag_names(),
                                     open_swarm, read_recording};
  return swarm::view::view_main(argc, argv, live, std::cout, std::cerr);
}
