#include "experiment/experiment.h"

#include "util/text.h"
#include "monitor/run_folder.h"

#include <algorithm>

namespace swarm::experiment {
namespace {

ConfigError def_error(const ExperimentFile& f, const DefError& e,
                      std::string (*in_file)(const std::string&)) {
  const std::string field = in_file(e.field);
  // Renamed or indexed ("arena.boxes[2]" is "arena.obstacle"): say which.
  const std::string reason = field == e.field ? e.reason : to_string(e);
  return f.error_at(field, reason);
}

std::string world_field_in_file(const std::string& field) {
  static const std::pair<const char*, const char*> kRenamed[] = {
      {"robot_count", "robots"},
      {"schedule", "seasons"},
      {"arena.boxes", "arena.obstacle"},
      {"arena.walls", "arena.wall"},
      {"plants.count_season1", "plants.season1_count"},
      {"plants.count_season2", "plants.season2_count"},
      {"plants.count_season3", "plants.season3_count"},
      {"grid_cell", "arena"},  // not in the file: the arena decides it
  };
  for (const auto& [def, file] : kRenamed) {
    if (field.rfind(def, 0) == 0) return file;
  }
  return field;  // arena.width, body.*, plants.*: the same names
}

std::string robot_field_in_file(const std::string& field) {
  if (field == "evolution.fixed_tau") return "tau.fixed";
  if (field == "evolution.tau_min") return "tau.self_adaptive.min";
  if (field == "evolution.tau_max") return "tau.self_adaptive.max";
  return field;  // evolution.*, newscast.*, body.*: the same names
}

}  // namespace

std::vector<ConfigError> load_setup(const std::string& config_path, const Overrides& o,
                                    Setup* out) {
  ExperimentFile file;
  std::vector<ConfigError> errors;
  if (!config_path.empty()) errors = file.load(config_path);
  if (errors.empty()) errors = apply_overrides(o, &file);
  if (errors.empty()) errors = make_setup(file, out);
  return errors;
}

std::string tau_label(const robot::EvolutionDef& e) {
  return monitor::tau_label(e.self_adaptive_tau, e.fixed_tau);
}

std::vector<ConfigError> make_setup(const ExperimentFile& f, Setup* out) {
  std::vector<ConfigError> errors;
  const auto& e = f.experiment();
  Setup s;
  if (e.has_name()) s.name = e.name();
  if (e.has_seed()) s.seed = e.seed();
  if (e.has_ticks()) s.ticks = e.ticks();

  // World.
  auto& w = s.world;
  w.seed = s.seed;
  if (e.has_robots()) w.robot_count = static_cast<int>(e.robots());
  if (e.has_arena()) {
    const auto& a = e.arena();
    if (a.has_width()) w.arena.width = a.width();
    if (a.has_height()) w.arena.height = a.height();
    if (a.obstacle_size() > 0 || a.wall_size() > 0) {
      w.arena.boxes.clear();
      w.arena.walls.clear();
      for (const auto& b : a.obstacle()) {
        w.arena.boxes.push_back({b.min_x(), b.min_y(), b.max_x(), b.max_y()});
      }
      for (const auto& seg : a.wall()) {
        w.arena.walls.push_back({{seg.x0(), seg.y0()}, {seg.x1(), seg.y1()}});
      }
    }
  }
  if (e.has_body()) {
    const auto& b = e.body();
    if (b.has_diameter()) w.body.diameter = b.diameter();
    if (b.has_max_speed()) w.body.max_speed = b.max_speed();
    if (b.has_max_turn_deg()) w.body.max_turn_deg = b.max_turn_deg();
    if (b.has_proximity_range()) w.body.proximity_range = b.proximity_range();
    if (b.has_plant_ray_range()) w.body.plant_ray_range = b.plant_ray_range();
    if (b.has_smell_range()) w.body.smell_range = b.smell_range();
  }
  if (e.has_plants()) {
    const auto& p = e.plants();
    if (p.has_radius()) w.plants.radius = p.radius();
    if (p.has_season1_count()) w.plants.count_season1 = static_cast<int>(p.season1_count());
    if (p.has_season2_count()) w.plants.count_season2 = static_cast<int>(p.season2_count());
    if (p.has_season3_count()) w.plants.count_season3 = static_cast<int>(p.season3_count());
  }
  // Seasons in succession, an equal share of the run each (docs/design.md, "The robot and the world").
  w.schedule.clear();
  if (e.seasons_size() == 0) {
    w.schedule.push_back({0, 1});
  } else {
    const uint64_t k = static_cast<uint64_t>(e.seasons_size());
    for (uint64_t i = 0; i < k; ++i) {
      w.schedule.push_back({s.ticks * i / k, static_cast<int>(e.seasons(static_cast<int>(i)))});
    }
  }
  // The body's contact skin is no field of the file: a diameter too small
  // for it is the diameter's fault.
  if (w.body.diameter < 100.0 * w.body.contact_skin) {
    errors.push_back(f.error_at("body.diameter", "must be at least " + util::format_number(100.0 * w.body.contact_skin) +
                                                     " (got " + util::format_number(w.body.diameter) + ")"));
  } else if (DefError e = world::validate(w); !e.ok()) {
    errors.push_back(def_error(f, e, world_field_in_file));
  }

  // Robots.
  s.robot.body = w.body;  // the robot drives the body the world moves
  auto& ev = s.robot.evolution;
  if (e.has_tau()) {
    if (e.tau().has_fixed()) {
      ev.self_adaptive_tau = false;
      ev.fixed_tau = e.tau().fixed();
    } else {
      ev.self_adaptive_tau = true;
      if (e.tau().self_adaptive().has_min()) ev.tau_min = e.tau().self_adaptive().min();
      if (e.tau().self_adaptive().has_max()) ev.tau_max = e.tau().self_adaptive().max();
    }
  }
  if (e.has_evolution()) {
    const auto& v = e.evolution();
    if (v.has_mu()) ev.mu = v.mu();
    if (v.has_rho()) ev.rho = v.rho();
    if (v.has_sigma_floor()) ev.sigma_floor = v.sigma_floor();
    if (v.has_x_tau_step()) ev.x_tau_step = v.x_tau_step();
    if (v.bounds() == proto::Evolution::FLOOR_ONLY) ev.bounds = robot::GeneBounds::kFloorOnly;
    if (v.bounds() == proto::Evolution::BOUNDED) ev.bounds = robot::GeneBounds::kBounded;
    if (v.has_sigma_max()) ev.sigma_max = v.sigma_max();
    if (v.has_weight_max()) ev.weight_max = v.weight_max();
  }
  if (DefError e = robot::validate(ev); !e.ok()) {
    errors.push_back(def_error(f, e.within("evolution"), robot_field_in_file));
  }
  // Said where the file can change it, not as the newscast's limit.
  if (ev.mu > s.robot.newscast.max_population) {
    errors.push_back(f.error_at("evolution.mu", "must be at most " + std::to_string(s.robot.newscast.max_population) +
                                                    ": a gossip item carries at most that many genomes (got " +
                                                    std::to_string(ev.mu) + ")"));
  }
  auto& nc = s.robot.newscast;
  // Gossip from ids outside the swarm is refused (robot ids are 0..N-1).
  nc.max_robot_id = static_cast<uint32_t>(std::max(w.robot_count, 1) - 1);
  // F = 100 plants / tau (paper §3.4), and a robot eats at most every plant
  // in one tick: the largest fitness an honest evaluation can have.
  nc.max_fitness = 100.0 * w.plants.most();
  if (e.has_newscast()) {
    const auto& n = e.newscast();
    if (n.has_enabled()) s.gossip = n.enabled();
    if (n.has_cache_size()) nc.cache_size = n.cache_size();
    if (n.has_period()) nc.period = n.period();
    if (n.has_reply_timeout()) nc.reply_timeout = n.reply_timeout();
    if (n.has_seed_contact()) nc.seed_contact = n.seed_contact();
  }
  if (DefError e = robot::validate(nc); !e.ok()) {
    errors.push_back(def_error(f, e.within("newscast"), robot_field_in_file));
  }

  // Radio faults.
  if (e.has_radio()) {
    const auto& r = e.radio();
    if (r.has_loss()) s.faults.loss = r.loss();
    if (r.has_p_good_to_bad() && r.p_good_to_bad() > 0) {
      s.faults.gilbert_elliott = true;
      s.faults.p_good_to_bad = r.p_good_to_bad();
    }
    if (r.has_p_bad_to_good()) s.faults.p_bad_to_good = r.p_bad_to_good();
    if (r.has_loss_in_good()) s.faults.loss_in_good = r.loss_in_good();
    if (r.has_loss_in_bad()) s.faults.loss_in_bad = r.loss_in_bad();
    if (r.has_delay()) s.faults.delay = r.delay();
    if (r.has_duplicate()) s.faults.duplicate = r.duplicate();
    if (r.has_reorder()) s.faults.reorder = r.reorder();
    if (r.has_reorder_max_ticks()) s.faults.reorder_max_ticks = r.reorder_max_ticks();
    for (const auto& p : r.partition()) {
      s.faults.partitions.push_back({p.has_groups() ? p.groups() : 2u, p.from_tick(), p.to_tick()});
    }
  }

  // Crashes: each within the run, and never more robots than are alive.
  for (int i = 0; i < e.crash_size(); ++i) {
    const auto& c = e.crash(i);
    if (c.at_tick() >= s.ticks) {
      errors.push_back(f.error_at("crash.at_tick",
                                  "must be before the run's end, tick " + std::to_string(s.ticks) + " (got " +
                                      std::to_string(c.at_tick()) + ")",
                                  i));
    }
    s.crashes.push_back({c.robots(), c.at_tick(), c.has_restart_tick() ? c.restart_tick() : 0});
  }
  if (!s.crashes.empty()) {
    std::vector<CrashEvent> plan;
    size_t bad = 0;
    const auto why = plan_crashes(s.crashes, static_cast<uint32_t>(s.world.robot_count), s.seed, &plan, &bad);
    if (!why.empty()) errors.push_back(f.error_at("crash.robots", why, static_cast<int>(bad)));
  }

  // Outputs.
  if (e.has_output()) {
    const auto& o = e.output();
    if (o.has_sample_step()) s.metrics.sample_step = o.sample_step();
    if (o.has_window()) s.metrics.window = o.window();
    if (o.has_checkpoint_every()) s.checkpoint_every = o.checkpoint_every();
    if (o.has_dir()) s.out_dir = o.dir();
    if (o.has_evaluations() &&
        !monitor::parse_evaluation_rows(o.evaluations(), &s.outputs.evaluations)) {
      errors.push_back(f.error_at("output.evaluations", "must be \"all\", \"children\" or "
                                                        "\"none\" (got \"" +
                                                            o.evaluations() + "\")"));
    }
    if (o.has_compress() && !util::parse_compression(o.compress(), &s.outputs.compress)) {
      errors.push_back(f.error_at("output.compress",
                                  "must be \"none\" or \"zstd\" (got \"" + o.compress() + "\")"));
    }
    if (o.has_view_every()) s.outputs.view_every = o.view_every();
    for (int i = 0; i < o.view_spans_size(); ++i) {
      const auto& span = o.view_spans(i);
      if (!span.has_first_tick() || !span.has_last_tick() || span.first_tick() > span.last_tick()) {
        errors.push_back(f.error_at("output.view_spans", "each span needs first_tick <= last_tick", i));
        continue;
      }
      s.outputs.view_spans.push_back({span.first_tick(), span.last_tick()});
    }
    if (o.view_spans_size() > 0 && s.outputs.view_every == 0) {
      errors.push_back(f.error_at("output.view_spans", "needs output.view_every (the ticks between views)"));
    }
  }
  // A sample step or window that the run never reaches makes a time series
  // of only its header: refused when the file sets it.
  if (e.output().has_sample_step() && s.metrics.sample_step > s.ticks) {
    errors.push_back(f.error_at("output.sample_step", "must be at most the run's " + std::to_string(s.ticks) +
                                                          " ticks (got " + std::to_string(s.metrics.sample_step) + ")"));
  }
  if (e.output().has_window() && s.metrics.window > s.ticks) {
    errors.push_back(f.error_at("output.window", "must be at most the run's " + std::to_string(s.ticks) +
                                                     " ticks (got " + std::to_string(s.metrics.window) + ")"));
  }
  if (s.metrics.window % s.metrics.sample_step != 0) {
    errors.push_back(f.error_at("output.window",
                                "must be a multiple of output.sample_step (" +
                                    std::to_string(s.metrics.sample_step) + "), got " +
                                    std::to_string(s.metrics.window)));
  }
  if (s.out_dir.empty()) {
    s.out_dir = "runs/" + s.name + "/" + monitor::kTauDirPrefix + tau_label(ev) + "/" +
                monitor::kSeedDirPrefix + std::to_string(s.seed);
  }
  if (errors.empty()) *out = std::move(s);
  return errors;
}

proto::Experiment effective_experiment(const Setup& s) {
  proto::Experiment e;
  e.set_name(s.name);
  e.set_seed(s.seed);
  e.set_ticks(s.ticks);
  e.set_robots(static_cast<uint32_t>(s.world.robot_count));
  for (const auto& ph : s.world.schedule) e.add_seasons(static_cast<uint32_t>(ph.season));
  auto* a = e.mutable_arena();
  a->set_width(s.world.arena.width);
  a->set_height(s.world.arena.height);
  for (const auto& b : s.world.arena.boxes) {
    auto* pb = a->add_obstacle();
    pb->set_min_x(b.x0);
    pb->set_min_y(b.y0);
    pb->set_max_x(b.x1);
    pb->set_max_y(b.y1);
  }
  for (const auto& wl : s.world.arena.walls) {
    auto* ps = a->add_wall();
    ps->set_x0(wl.a.x);
    ps->set_y0(wl.a.y);
    ps->set_x1(wl.b.x);
    ps->set_y1(wl.b.y);
  }
  auto* b = e.mutable_body();
  b->set_diameter(s.world.body.diameter);
  b->set_max_speed(s.world.body.max_speed);
  b->set_max_turn_deg(s.world.body.max_turn_deg);
  b->set_proximity_range(s.world.body.proximity_range);
  b->set_plant_ray_range(s.world.body.plant_ray_range);
  b->set_smell_range(s.world.body.smell_range);
  auto* p = e.mutable_plants();
  p->set_radius(s.world.plants.radius);
  p->set_season1_count(static_cast<uint32_t>(s.world.plants.count_season1));
  p->set_season2_count(static_cast<uint32_t>(s.world.plants.count_season2));
  p->set_season3_count(static_cast<uint32_t>(s.world.plants.count_season3));
  const auto& ev = s.robot.evolution;
  if (ev.self_adaptive_tau) {
    e.mutable_tau()->mutable_self_adaptive()->set_min(ev.tau_min);
    e.mutable_tau()->mutable_self_adaptive()->set_max(ev.tau_max);
  } else {
    e.mutable_tau()->set_fixed(ev.fixed_tau);
  }
  auto* v = e.mutable_evolution();
  v->set_mu(ev.mu);
  v->set_rho(ev.rho);
  v->set_sigma_floor(ev.sigma_floor);
  v->set_x_tau_step(ev.x_tau_step);
  if (ev.bounds == robot::GeneBounds::kBounded) {
    v->set_bounds(proto::Evolution::BOUNDED);
    v->set_sigma_max(ev.sigma_max);
    v->set_weight_max(ev.weight_max);
  } else {
    v->set_bounds(proto::Evolution::FLOOR_ONLY);
  }
  auto* n = e.mutable_newscast();
  n->set_enabled(s.gossip);
  n->set_cache_size(s.robot.newscast.cache_size);
  n->set_period(s.robot.newscast.period);
  n->set_reply_timeout(s.robot.newscast.reply_timeout);
  // Only when on: checkpoints made before the field existed stay resumable.
  if (s.robot.newscast.seed_contact > 0) n->set_seed_contact(s.robot.newscast.seed_contact);
  auto* r = e.mutable_radio();
  r->set_loss(s.faults.loss);
  r->set_p_good_to_bad(s.faults.gilbert_elliott ? s.faults.p_good_to_bad : 0.0);
  r->set_p_bad_to_good(s.faults.p_bad_to_good);
  r->set_loss_in_good(s.faults.loss_in_good);
  r->set_loss_in_bad(s.faults.loss_in_bad);
  r->set_delay(static_cast<uint32_t>(s.faults.delay));
  r->set_duplicate(s.faults.duplicate);
  r->set_reorder(s.faults.reorder);
  r->set_reorder_max_ticks(static_cast<uint32_t>(s.faults.reorder_max_ticks));
  for (const auto& p : s.faults.partitions) {
    auto* pp = r->add_partition();
    pp->set_groups(p.groups);
    pp->set_from_tick(p.from_tick);
    pp->set_to_tick(p.to_tick);
  }
  for (const auto& c : s.crashes) {
    auto* pc = e.add_crash();
    pc->set_robots(c.robots);
    pc->set_at_tick(c.at_tick);
    if (c.restart_tick != 0) pc->set_restart_tick(c.restart_tick);
  }
  auto* o = e.mutable_output();
  o->set_dir(s.out_dir);
  o->set_sample_step(s.metrics.sample_step);
  o->set_window(s.metrics.window);
  o->set_checkpoint_every(s.checkpoint_every);
  o->set_evaluations(monitor::evaluation_rows_name(s.outputs.evaluations));
  o->set_compress(compression_name(s.outputs.compress));
  // Only when asked: runs without views keep the experiment (and their
  // checkpoints' and summaries') of before views were.
  if (s.outputs.view_every > 0) o->set_view_every(s.outputs.view_every);
  for (const auto& [a, b] : s.outputs.view_spans) {
    auto* span = o->add_view_spans();
    span->set_first_tick(a);
    span->set_last_tick(b);
  }
  return e;
}

monitor::ReportLimits report_limits(const Setup& s) {
  const auto& e = s.robot.evolution;
  monitor::ReportLimits l;
  l.tau_min = e.self_adaptive_tau ? e.tau_min : e.fixed_tau;
  l.tau_max = e.self_adaptive_tau ? e.tau_max : e.fixed_tau;
  l.max_fitness = s.robot.newscast.max_fitness;
  return l;
}

}  // namespace swarm::experiment
