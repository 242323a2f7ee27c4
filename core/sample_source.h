#pragma once
// Where swarm_inspect's watch (inspect/watch.h) gets what it shows: the
// seam between its loop and DDS. dds/dds_inspector.h is the live one; the
// tests hand in a fake that scripts discovery and samples, so the loop is
// tested without a domain.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/inspected.h"

namespace swarm {

class SampleSource {
 public:
  virtual ~SampleSource() = default;
  // Participants alive now, the source's own excluded.
  virtual std::vector<ParticipantInfo> participants() = 0;
  // Readers and writers alive now, the source's own excluded.
  virtual std::vector<EndpointInfo> endpoints() = 0;
  // Starts or stops reading `topic` (all start on): while stopped the swarm
  // sends it nothing. False for a topic the source does not read.
  virtual bool listen(const std::string& topic, bool on) = 0;
  // Waits up to `timeout_ns` for samples, then hands each one to `f`.
  // Returns how many.
  virtual int poll(int64_t timeout_ns, const std::function<void(const InspectedSample&)>& f) = 0;
};

}  // namespace swarm
