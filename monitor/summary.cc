#include "monitor/summary.h"

#include <google/protobuf/util/json_util.h>

namespace swarm::monitor {

void fill_phase(const PhaseResult& r, proto::PhaseSummary* out) {
  out->set_season(r.season);
  out->set_start_tick(r.start_tick);
  out->set_end_tick(r.end_tick);
  out->set_plateau(r.plateau);
  out->set_convergence_ticks(r.convergence);
  out->set_mean_fitness_w(r.mean_fitness_w);
}

std::string to_json(const proto::RunSummary& s) {
  std::string out;
  google::protobuf::util::JsonPrintOptions opt;
  opt.add_whitespace = true;
  opt.always_print_primitive_fields = true;
  opt.preserve_proto_field_names = true;
  (void)google::protobuf::util::MessageToJsonString(s, &out, opt);
  return out;
}

std::string from_json(const std::string& json, proto::RunSummary* out) {
  google::protobuf::util::JsonParseOptions opt;
  opt.ignore_unknown_fields = true;
  const auto status = google::protobuf::util::JsonStringToMessage(json, out, opt);
  return status.ok() ? "" : std::string(status.message());
}

}  // namespace swarm::monitor
