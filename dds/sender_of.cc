#include "dds/sender_of.h"

#include <cstring>
#include <string>
#include <vector>

namespace swarm::dds {

Writer SenderOf::writer(dds_entity_t reader, dds_instance_handle_t publication) {
  if (const auto it = known_.find(publication); it != known_.end()) return it->second;
  dds_builtintopic_endpoint_t* e = dds_get_matched_publication_data(reader, publication);
  if (e == nullptr) return {};  // not remembered: it may match again
  Writer w;
  static_assert(sizeof e->participant_key.v == 16);
  std::memcpy(&w.process.hi, e->participant_key.v, 8);
  std::memcpy(&w.process.lo, e->participant_key.v + 8, 8);
  uint32_t n = 0;
  char** names = nullptr;
  std::vector<std::string> partitions;
  if (e->qos && dds_qget_partition(e->qos, &n, &names)) {
    for (uint32_t i = 0; i < n; ++i) {
      partitions.emplace_back(names[i]);
      dds_free(names[i]);
    }
    dds_free(names);
  }
  w.robot = robot_named(partitions);
  dds_builtintopic_free_endpoint(e);
  if (known_.size() >= kMax) known_.clear();
  known_.emplace(publication, w);
  return w;
}

}  // namespace swarm::dds
