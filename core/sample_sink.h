#pragma once
// Where swarm_inspect's replay (inspect/replay.h) puts recorded samples: the
// seam between its loop and DDS. dds/dds_replayer.h is the live one; the
// tests hand in a fake that matches readers late or refuses a sample, so
// the loop is tested without a domain.

#include <cstdint>
#include <string>

namespace swarm {

class SampleSink {
 public:
  virtual ~SampleSink() = default;
  // Readers that the writer of `topic` has matched.
  virtual uint32_t matched(const std::string& topic) const = 0;
  // Writes one sample as recorded (its CDR bytes): "" or why it was not
  // written, e.g. a reliable reader that took nothing for `patience_ns`.
  virtual std::string write(const std::string& topic, const std::string& cdr, int64_t patience_ns) = 0;
  // Waits up to `timeout_ns` for reliable readers to acknowledge every
  // sample written.
  virtual void wait_for_acks(int64_t timeout_ns) = 0;
};

}  // namespace swarm
