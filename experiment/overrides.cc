// The experiment flags (--tau, --seed, ..., --view-spans) as overrides of
// the experiment file: their names, and each applied to the file's message
// before its Setup is made, refused with the flag's name.
#include "experiment/experiment.h"

#include <sstream>

#include "util/text.h"

namespace swarm::experiment {
namespace {

ConfigError flag_error(const std::string& flag, const std::string& reason) {
  return {"command line", 0, 0, "--" + flag, reason};
}

// A Def's error as a config error at the line of the file that set that
// field: `in_file` maps the Def's field path to the file's.
}  // namespace

std::vector<ConfigError> apply_overrides(const Overrides& o, ExperimentFile* f) {
  std::vector<ConfigError> errors;
  auto& e = f->mutable_experiment();
  uint64_t v = 0;
  if (!o.tau.empty()) {
    if (o.tau == "adaptive" || o.tau == "self-adaptive" || o.tau == "self_adaptive") {
      if (!e.tau().has_self_adaptive()) e.mutable_tau()->mutable_self_adaptive();
    } else if (util::parse_u64(o.tau, &v) && v >= 1 && v <= 1'000'000) {
      e.mutable_tau()->set_fixed(static_cast<uint32_t>(v));
    } else {
      errors.push_back(flag_error("tau", "must be 'adaptive' or ticks in [1, 1000000], got '" +
                                             o.tau + "'"));
    }
  }
  if (!o.seed.empty()) {
    if (util::parse_u64(o.seed, &v)) e.set_seed(v);
    else errors.push_back(flag_error("seed", "must be a whole number, got '" + o.seed + "'"));
  }
  if (!o.ticks.empty()) {
    if (util::parse_u64(o.ticks, &v) && v >= 1) e.set_ticks(v);
    else errors.push_back(flag_error("ticks", "must be a whole number >= 1, got '" + o.ticks + "'"));
  }
  if (!o.robots.empty()) {
    if (util::parse_u64(o.robots, &v) && v >= 1 && v <= 1000) e.set_robots(static_cast<uint32_t>(v));
    else errors.push_back(flag_error("robots", "must be in [1, 1000], got '" + o.robots + "'"));
  }
  if (!o.seasons.empty()) {
    e.clear_seasons();
    std::stringstream ss(o.seasons);
    std::string part;
    while (std::getline(ss, part, ',')) {
      if (util::parse_u64(part, &v) && v >= 1 && v <= 3) {
        e.add_seasons(static_cast<uint32_t>(v));
      } else {
        errors.push_back(flag_error("seasons", "must be a list like 2,1,3 of seasons 1-3, got '" +
                                                   o.seasons + "'"));
        break;
      }
    }
  }
  if (!o.out.empty()) e.mutable_output()->set_dir(o.out);
  monitor::EvaluationRows rows;
  if (!o.evaluations.empty()) {
    if (monitor::parse_evaluation_rows(o.evaluations, &rows)) {
      e.mutable_output()->set_evaluations(o.evaluations);
    } else {
      errors.push_back(flag_error("evaluations", "must be all, children or none, got '" +
                                                     o.evaluations + "'"));
    }
  }
  util::Compression compress;
  if (!o.compress.empty()) {
    if (util::parse_compression(o.compress, &compress)) {
      e.mutable_output()->set_compress(o.compress);
    } else {
      errors.push_back(flag_error("compress", "must be none or zstd, got '" + o.compress + "'"));
    }
  }
  if (!o.view_every.empty()) {
    uint64_t v = 0;
    if (util::parse_u64(o.view_every, &v)) {
      e.mutable_output()->set_view_every(v);
    } else {
      errors.push_back(flag_error("view-every", "must be a whole number of ticks (0: no view file), got '" +
                                                    o.view_every + "'"));
    }
  }
  if (!o.view_spans.empty()) {
    e.mutable_output()->clear_view_spans();
    for (const auto& part : util::split(o.view_spans, ',')) {
      const auto dash = part.find('-');
      uint64_t a = 0, b = 0;
      if (dash == std::string::npos || !util::parse_u64(part.substr(0, dash), &a) ||
          !util::parse_u64(part.substr(dash + 1), &b)) {
        errors.push_back(flag_error("view-spans", "must be ranges of ticks FIRST-LAST, comma-separated "
                                                  "(e.g. 0-20000,14980000-15000000), got '" + o.view_spans + "'"));
        break;
      }
      auto* span = e.mutable_output()->add_view_spans();
      span->set_first_tick(a);
      span->set_last_tick(b);
    }
  }
  return errors;
}

std::vector<std::string> experiment_flag_names() {
  return {"config", "tau", "seed", "ticks", "robots", "seasons", "out", "evaluations", "compress", "view-every",
          "view-spans"};
}

Overrides overrides_from(const util::Flags& flags) {
  return {flags.get("tau"),    flags.get("seed"),    flags.get("ticks"),
          flags.get("robots"), flags.get("seasons"), flags.get("out"),
          flags.get("evaluations"), flags.get("compress"), flags.get("view-every"), flags.get("view-spans")};
}

}  // namespace swarm::experiment
