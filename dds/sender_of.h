#pragma once
// Which process wrote a sample (issue 33): the GUID of the participant that
// owns the writer named in its sample info, as core/sender_binding.h binds
// it. Cyclone allocates an answer per call (dds_get_matched_publication_
// data), so each writer's answer is kept; the table is bounded (cleared
// past kMax writers: a stranger writing from thousands of writers costs
// lookups, not memory).

#include <dds/dds.h>

#include <cstddef>
#include <unordered_map>

#include "core/sender_binding.h"

namespace swarm::dds {

class SenderOf {
 public:
  static constexpr size_t kMax = 4096;
  // The participant of writer `publication` as matched by `reader`; unknown
  // ({0, 0}) if the writer is no longer matched.
  SenderId operator()(dds_entity_t reader, dds_instance_handle_t publication);

 private:
  std::unordered_map<dds_instance_handle_t, SenderId> known_;
};

}  // namespace swarm::dds
