#pragma once
// Recorded samples (swarm_inspect record: each one's CDR bytes) decoded as
// the inspector decodes live ones (dds/dds_topics.h, the swarm's own
// checks), with no swarm to talk to: the participant that lends Cyclone's
// types is alone on its domain (no multicast, no peers, no numbered port),
// so nothing hears it and it hears nothing. swarm_view replays recordings
// with it.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/inspected.h"

struct ddsi_sertype;

namespace swarm::dds {

class CdrDecoder {
 public:
  // Throws std::invalid_argument for a topic not of the swarm, DdsError
  // when Cyclone refuses.
  explicit CdrDecoder(const std::vector<std::string>& topics);
  ~CdrDecoder();
  CdrDecoder(const CdrDecoder&) = delete;
  CdrDecoder& operator=(const CdrDecoder&) = delete;

  // Sets out->message from `cdr`, or out->why; false for a topic not given
  // to the constructor.
  bool decode(const std::string& topic, const std::string& cdr, InspectedSample* out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarm::dds
