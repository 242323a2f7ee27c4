#pragma once
// `swarm_inspect ls`'s doctor: what `ros2 doctor` would flag, for the swarm's
// topics. A writer no reader matches (same topic, a shared partition), and
// pairs that share topic and partition but cannot match because of their
// QoS (a reliable reader and a best-effort writer; a transient-local reader
// and a volatile writer; different type names). Pure.

#include <string>
#include <vector>

namespace swarm::inspect {

struct Endpoint {
  std::string id;         // e.g. its GUID
  bool writer = false;
  std::string topic, type;
  bool reliable = false, transient_local = false;
  std::vector<std::string> partitions;  // empty: the default partition ""
  bool ours = false;      // an inspector's own reader: does not count as a match
  bool for_watchers = false;  // a writer only watchers read (swarm_lockstep): no reader is fine
};

struct EndpointProblem {
  std::string kind;       // "no reader", "qos mismatch"
  std::string topic;
  std::string writer, reader;  // ids; reader empty for "no reader"
  std::string why;
};

// Partition names may hold DDS wildcards (* and ?) on either side.
bool partitions_meet(const std::vector<std::string>& a, const std::vector<std::string>& b);
std::vector<EndpointProblem> check_endpoints(const std::vector<Endpoint>& endpoints);

}  // namespace swarm::inspect
