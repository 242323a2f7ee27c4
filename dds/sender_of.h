#pragma once
// Which process wrote a sample (issue 33): the GUID of the participant that
// owns the writer named in its sample info, as core/sender_binding.h binds
// it, and the robot its partitions name (core/run_partition.h: under DDS
// Security only robot k's certificate may write in robot k's partition).
// Cyclone allocates an answer per call (dds_get_matched_publication_data),
// so each writer's answer is kept; the table is bounded (cleared past kMax
// writers: a stranger writing from thousands of writers costs lookups, not
// memory).

#include <dds/dds.h>

#include <cstddef>
#include <unordered_map>

#include "core/run_partition.h"
#include "core/sender_binding.h"

namespace swarm::dds {

struct Writer {
  SenderId process;               // {0, 0}: unknown
  uint32_t robot = kNamesNoRobot;  // the robot its partitions name (robot_named)
};

class SenderOf {
 public:
  static constexpr size_t kMax = 4096;
  // Writer `publication` as matched by `reader`; unknown if the writer is
  // no longer matched.
  Writer writer(dds_entity_t reader, dds_instance_handle_t publication);
  SenderId operator()(dds_entity_t reader, dds_instance_handle_t publication) {
    return writer(reader, publication).process;
  }

 private:
  std::unordered_map<dds_instance_handle_t, Writer> known_;
};

}  // namespace swarm::dds
