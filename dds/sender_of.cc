#include "dds/sender_of.h"

#include <cstring>

namespace swarm::dds {

SenderId SenderOf::operator()(dds_entity_t reader, dds_instance_handle_t publication) {
  if (const auto it = known_.find(publication); it != known_.end()) return it->second;
  dds_builtintopic_endpoint_t* e = dds_get_matched_publication_data(reader, publication);
  if (e == nullptr) return {};  // not remembered: it may match again
  SenderId s;
  static_assert(sizeof e->participant_key.v == 16);
  std::memcpy(&s.hi, e->participant_key.v, 8);
  std::memcpy(&s.lo, e->participant_key.v + 8, 8);
  dds_builtintopic_free_endpoint(e);
  if (known_.size() >= kMax) known_.clear();
  known_.emplace(publication, s);
  return s;
}

}  // namespace swarm::dds
