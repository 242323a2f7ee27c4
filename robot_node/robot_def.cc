#include "robot_node/robot_def.h"

#include <cmath>
#include <string>

#include "util/text.h"

namespace swarm::robot {

const char* to_string(GeneBounds b) {
  return b == GeneBounds::kFloorOnly ? "floor_only" : "bounded";
}

GeneSpace gene_space(const EvolutionDef& d) {
  GeneSpace s;
  s.sigma_min = d.sigma_floor;
  if (d.bounds == GeneBounds::kBounded) {
    s.weight_max = d.weight_max;
    s.sigma_max = d.sigma_max;
  }
  return s;
}

DefError validate(const EvolutionDef& d) {
  if (d.mu < 1) return {"mu", "must be >= 1 (got " + std::to_string(d.mu) + ")"};
  if (!(d.rho >= 0.0 && d.rho <= 1.0)) return {"rho", "must be in [0,1] (got " + util::format_number(d.rho) + ")"};
  if (d.fixed_tau < 1) return {"fixed_tau", "must be >= 1"};
  if (d.tau_min < 1) return {"tau_min", "must be >= 1"};
  if (d.tau_min > d.tau_max) {
    return {"tau_min", "must be <= tau_max (got " + std::to_string(d.tau_min) + " > " +
                           std::to_string(d.tau_max) + ")"};
  }
  if (!(std::isfinite(d.sigma_floor) && d.sigma_floor > 0.0)) {
    return {"sigma_floor", "must be finite and > 0 (got " + util::format_number(d.sigma_floor) + ")"};
  }
  if (!(d.sigma_floor < kGeneNumericLimit)) {
    return {"sigma_floor", "must be < 1e30 (got " + util::format_number(d.sigma_floor) + ")"};
  }
  if (d.bounds == GeneBounds::kBounded) {
    if (!(std::isfinite(d.sigma_max) && d.sigma_max >= d.sigma_floor &&
          d.sigma_max <= kGeneNumericLimit)) {
      return {"sigma_max", "must be in [sigma_floor, 1e30] (got " + util::format_number(d.sigma_max) + ")"};
    }
    if (!(std::isfinite(d.weight_max) && d.weight_max >= 1.0 &&
          d.weight_max <= kGeneNumericLimit)) {
      // >= 1: the initial weights are U[0,1] (paper §3.3).
      return {"weight_max", "must be in [1, 1e30] (got " + util::format_number(d.weight_max) + ")"};
    }
  } else if (d.bounds != GeneBounds::kFloorOnly) {
    return {"bounds", "must be floor_only or bounded"};
  }
  // x_tau lives in [0, 1] (reflected there): with a step beyond that, a
  // child's x_tau is all but uniform, its tau no longer inherited; it runs,
  // but it is no self-adaptation.
  if (!(std::isfinite(d.x_tau_step) && d.x_tau_step >= 0.0 && d.x_tau_step <= 1.0)) {
    return {"x_tau_step", "must be in [0, 1], the range of x_tau (got " + util::format_number(d.x_tau_step) + ")"};
  }
  return {};
}

DefError validate(const NewscastDef& d) {
  if (d.cache_size < 1) return {"cache_size", "must be >= 1"};
  if (d.period < 1) return {"period", "must be >= 1"};
  if (d.reply_timeout < 1) return {"reply_timeout", "must be >= 1"};
  if (d.max_robot_id >= (1u << 24)) {
    return {"max_robot_id", "must be < 2^24 (genome ids are robot id << 40 | serial)"};
  }
  if (d.max_message_items < d.cache_size + 1) {
    return {"max_message_items", "must be >= cache_size + 1 (a cache plus the sender's own item)"};
  }
  if (d.max_population < 1) return {"max_population", "must be >= 1"};
  if (!(d.seed_contact >= 0.0 && d.seed_contact <= 1.0)) return {"seed_contact", "must be in [0, 1]"};
  if (d.max_item_age != 0 && d.max_item_age < d.period) {
    return {"max_item_age", "must be 0 (off) or >= period"};
  }
  if (!(d.max_fitness > 0.0)) return {"max_fitness", "must be > 0"};
  return {};
}

DefError validate(const RobotDef& d) {
  if (DefError e = validate(d.body); !e.ok()) return e.within("body");
  if (DefError e = validate(d.evolution); !e.ok()) return e.within("evolution");
  if (DefError e = validate(d.newscast); !e.ok()) return e.within("newscast");
  if (d.newscast.max_population < d.evolution.mu) {
    return {"newscast.max_population", "must be >= evolution.mu (peers advertise mu genomes)"};
  }
  return {};
}

}  // namespace swarm::robot
