#include "inspect/endpoint_check.h"

#include <fnmatch.h>

namespace swarm::inspect {
namespace {

bool name_meets(const std::string& a, const std::string& b) {
  return fnmatch(a.c_str(), b.c_str(), 0) == 0 || fnmatch(b.c_str(), a.c_str(), 0) == 0;
}

std::string mismatch(const Endpoint& w, const Endpoint& r) {
  if (w.type != r.type) return "type " + w.type + " written, " + r.type + " read";
  if (r.reliable && !w.reliable) return "the reader asks for reliable, the writer is best-effort";
  if (r.transient_local && !w.transient_local) {
    return "the reader asks for transient-local, the writer is volatile";
  }
  return "";
}

}  // namespace

bool partitions_meet(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  static const std::vector<std::string> kDefault{""};
  const auto& pa = a.empty() ? kDefault : a;
  const auto& pb = b.empty() ? kDefault : b;
  for (const auto& x : pa) {
    for (const auto& y : pb) {
      if (name_meets(x, y)) return true;
    }
  }
  return false;
}

std::vector<EndpointProblem> check_endpoints(const std::vector<Endpoint>& endpoints) {
  std::vector<EndpointProblem> out;
  for (const Endpoint& w : endpoints) {
    if (!w.writer) continue;
    bool matched = false;
    for (const Endpoint& r : endpoints) {
      if (r.writer || r.topic != w.topic || !partitions_meet(w.partitions, r.partitions)) continue;
      const std::string why = mismatch(w, r);
      if (!why.empty()) {
        out.push_back({"qos mismatch", w.topic, w.id, r.id, why});
      } else if (!r.ours) {
        matched = true;
      }
    }
    if (!matched && !w.for_watchers) {
      out.push_back({"no reader", w.topic, w.id, "", "no reader of the swarm matches it"});
    }
  }
  return out;
}

}  // namespace swarm::inspect
