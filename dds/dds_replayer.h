#pragma once
// swarm_inspect replay's DDS edge: puts recorded samples (their CDR bytes,
// inspect/recording.h) back onto a domain as they travelled, for the other
// commands to inspect.

#include <cstdint>
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "core/sample_sink.h"
#include "dds/dds_config.h"
#include "util/stop.h"

namespace swarm::dds {

// Body topics on D, gossip on D+1 in partition "robot.replay" (which an
// inspector's "robot.*" reads; the robots' own partitions are not
// reproduced).
class DdsReplayer : public SampleSink {
 public:
  // Throws DdsError. `stop`: write() gives up waiting for a lagging reader
  // once it is set.
  DdsReplayer(uint32_t domain, const NetworkDef& net, const std::vector<std::string>& topics,
              const std::atomic<bool>& stop = util::stop_flag());
  ~DdsReplayer() override;
  DdsReplayer(const DdsReplayer&) = delete;
  DdsReplayer& operator=(const DdsReplayer&) = delete;

  // Readers our writer of `topic` has matched.
  uint32_t matched(const std::string& topic) const override;
  // "" or the reason (unknown topic, bytes that do not make a sample, a
  // reliable reader that took nothing for `patience_ns`). A reliable
  // writer whose readers lag blocks for its max_blocking_time (100 ms) and
  // then fails; write() tries again, so a slow reader (a sanitized echo)
  // is waited for instead of its sample being lost. Gives up early when
  // `stop` is set.
  std::string write(const std::string& topic, const std::string& cdr, int64_t patience_ns) override;
  // Waits (bounded) until every sample written is acknowledged by reliable
  // readers (best-effort ones, like an inspector's, need no wait).
  void wait_for_acks(int64_t timeout_ns) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarm::dds
