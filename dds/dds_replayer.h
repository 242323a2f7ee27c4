#pragma once
// swarm_inspect replay's DDS edge: puts recorded samples (their CDR bytes,
// inspect/recording.h) back onto a domain as they travelled, for the other
// commands to inspect.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dds/dds_config.h"

namespace swarm::dds {

// Body topics on D, gossip on D+1 in partition "robot.replay" (which an
// inspector's "robot.*" reads; the robots' own partitions are not
// reproduced).
class DdsReplayer {
 public:
  DdsReplayer(uint32_t domain, const NetworkDef& net, const std::vector<std::string>& topics);
  ~DdsReplayer();
  DdsReplayer(const DdsReplayer&) = delete;
  DdsReplayer& operator=(const DdsReplayer&) = delete;

  // Readers our writer of `topic` has matched.
  uint32_t matched(const std::string& topic) const;
  // "" or the reason (unknown topic, bytes that do not make a sample, a
  // reliable reader that took nothing for `patience_ns`). A reliable
  // writer whose readers lag blocks for its max_blocking_time (100 ms) and
  // then fails; write() tries again, so a slow reader (a sanitized echo)
  // is waited for instead of its sample being lost. Gives up early when a
  // stop is requested.
  std::string write(const std::string& topic, const std::string& cdr, int64_t patience_ns);
  // Waits (bounded) until every sample written is acknowledged by reliable
  // readers (best-effort ones, like an inspector's, need no wait).
  void wait_for_acks(int64_t timeout_ns);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarm::dds
