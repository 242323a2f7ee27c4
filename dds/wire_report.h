#pragma once
// EvaluationReport <-> swarm_dds_EvaluationReport (topic swarm_report,
// robot -> monitor). Its protobuf twin, for the robot process's checkpoint,
// is robot_node/state_codec.h (save_report, load_report); its JSON
// inspect/sample_json.h.

#include <cstdint>
#include <string>

#include "core/messages.h"
#include "swarm_dds.h"

namespace swarm::dds {

// `out->cache_peers` borrows `r.cache_peers`: `r` must outlive the write.
void to_wire(const EvaluationReport& r, swarm_dds_EvaluationReport* out);
// Refuses a report from a robot not below `robots`, with a non-finite or
// negative fitness (or a non-finite genome fitness), tau 0, more cache
// peers than robots or one not below `robots`, or a non-finite or negative
// cache age. Whether the report is one an honest evaluation gives is the
// monitor's to judge (monitor::ReportLimits). `out` is untouched when refused.
std::string from_wire(const swarm_dds_EvaluationReport& in, uint32_t robots, EvaluationReport* out);

}  // namespace swarm::dds
