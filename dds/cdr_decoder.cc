#include "dds/cdr_decoder.h"

#include <dds/ddsi/ddsi_serdata.h>

#include "dds/dds_bus.h"
#include "dds/dds_entities.h"
#include "dds/dds_topics.h"

namespace swarm::dds {
namespace {

// Any id will do: with no peers, no multicast and no participant index,
// the participant sends to no one and is on no port another one sends to.
constexpr uint32_t kAloneDomain = 0;

std::string alone_config() {
  return "<CycloneDDS><Domain id=\"" + std::to_string(kAloneDomain) +
         "\"><General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
         "<AllowMulticast>false</AllowMulticast></General>"
         "<Discovery><ParticipantIndex>none</ParticipantIndex></Discovery></Domain></CycloneDDS>";
}

}  // namespace

struct CdrDecoder::Impl {
  struct In {
    const TopicDef* def = nullptr;
    Entity probe;  // holds `type`
    const ddsi_sertype* type = nullptr;
  };
  std::shared_ptr<Entity> domain;  // declared first: destroyed last
  Entity participant;
  std::map<std::string, In> in;
};

CdrDecoder::CdrDecoder(const std::vector<std::string>& topics) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.domain = acquire_domain(kAloneDomain, alone_config());
  m.participant = create_participant(kAloneDomain);
  for (const auto& name : topics) {
    Impl::In i;
    i.def = find_topic(name);
    i.type = sertype_of(m.participant, *i.def, &i.probe);
    m.in.emplace(name, std::move(i));
  }
}

CdrDecoder::~CdrDecoder() = default;

bool CdrDecoder::decode(const std::string& topic, const std::string& cdr, InspectedSample* out) const {
  const auto it = impl_->in.find(topic);
  if (it == impl_->in.end()) return false;
  out->topic = topic;
  out->bytes = uint32_t(cdr.size());
  ddsrt_iovec_t iov;
  iov.iov_base = const_cast<char*>(cdr.data());
  iov.iov_len = static_cast<ddsrt_iov_len_t>(cdr.size());
  ddsi_serdata* sd = ddsi_serdata_from_ser_iov(it->second.type, SDK_DATA, 1, &iov, cdr.size());
  if (!sd) {
    out->why = "bytes that do not make a " + topic + " sample";
    return true;
  }
  decode_sample(*it->second.def, sd, out);
  ddsi_serdata_unref(sd);
  return true;
}

}  // namespace swarm::dds
