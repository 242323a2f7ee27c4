#include "experiment/config.h"

#include "util/file_io.h"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace swarm::experiment {
namespace {

using google::protobuf::Descriptor;
using google::protobuf::FieldDescriptor;
using google::protobuf::TextFormat;

class Collector : public google::protobuf::io::ErrorCollector {
 public:
  Collector(const std::string& file, std::vector<ConfigError>* errors)
      : file_(file), errors_(errors) {}
  void AddError(int line, google::protobuf::io::ColumnNumber column,
                const std::string& message) override {
    errors_->push_back({file_, line + 1, column + 1, "", message});
  }
  void AddWarning(int, google::protobuf::io::ColumnNumber, const std::string&) override {}

 private:
  const std::string& file_;
  std::vector<ConfigError>* errors_;
};

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream ss(path);
  std::string p;
  while (std::getline(ss, p, '.')) parts.push_back(p);
  return parts;
}

}  // namespace

std::string ConfigError::to_string() const {
  std::ostringstream os;
  os << file;
  if (line > 0) os << ":" << line;
  if (column > 0) os << ":" << column;
  os << ": ";
  if (!field.empty()) os << "field '" << field << "': ";
  os << reason;
  return os.str();
}

std::string to_string(const std::vector<ConfigError>& errors) {
  std::string s;
  for (const auto& e : errors) s += e.to_string() + "\n";
  return s;
}

struct ExperimentFile::Impl {
  TextFormat::ParseInfoTree tree;
};

ExperimentFile::ExperimentFile() : impl_(std::make_unique<Impl>()) {}
ExperimentFile::~ExperimentFile() = default;

ConfigError ExperimentFile::error_at(const std::string& field_path, const std::string& reason,
                                     int index) const {
  ConfigError err{file_, 0, 0, field_path, reason};
  const TextFormat::ParseInfoTree* tree = &impl_->tree;
  const Descriptor* desc = proto::Experiment::descriptor();
  for (const auto& name : split_path(field_path)) {
    if (tree == nullptr || desc == nullptr) break;
    const FieldDescriptor* fd = desc->FindFieldByName(name);
    if (fd == nullptr) break;
    // Repeated fields: the occurrence asked for (the first by default).
    const int at = fd->is_repeated() ? index : -1;
    const auto loc = tree->GetLocation(fd, at);
    if (loc.line >= 0) {
      err.line = loc.line + 1;
      err.column = loc.column + 1;
    }
    if (fd->type() != FieldDescriptor::TYPE_MESSAGE) break;
    tree = tree->GetTreeForNested(fd, at);
    desc = fd->message_type();
  }
  return err;
}

// 1e300 rather than 1.000000e+300.
static std::string compact(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

bool run_name_is_plain(const std::string& name) {
  if (name.empty() || name.size() > 100 || name[0] == '.') return false;
  for (unsigned char c : name) {
    if (!(std::isalnum(c) || c == '-' || c == '_' || c == '.')) return false;
  }
  return true;
}

namespace {

// Every enum field set to a number its type does not name, by path.
std::vector<std::pair<std::string, int>> unknown_enum_values(const google::protobuf::Message& m,
                                                             const std::string& prefix) {
  using google::protobuf::FieldDescriptor;
  std::vector<std::pair<std::string, int>> out;
  const auto* refl = m.GetReflection();
  std::vector<const FieldDescriptor*> fields;
  refl->ListFields(m, &fields);
  for (const FieldDescriptor* f : fields) {
    const std::string path = prefix + f->name();
    if (f->type() == FieldDescriptor::TYPE_ENUM) {
      const int n = f->is_repeated() ? refl->FieldSize(m, f) : 1;
      for (int i = 0; i < n; ++i) {
        const int v = f->is_repeated() ? refl->GetRepeatedEnumValue(m, f, i) : refl->GetEnumValue(m, f);
        if (f->enum_type()->FindValueByNumber(v) == nullptr) out.emplace_back(path, v);
      }
    } else if (f->type() == FieldDescriptor::TYPE_MESSAGE) {
      const int n = f->is_repeated() ? refl->FieldSize(m, f) : 1;
      for (int i = 0; i < n; ++i) {
        const auto& sub = f->is_repeated() ? refl->GetRepeatedMessage(m, f, i) : refl->GetMessage(m, f);
        for (auto& e : unknown_enum_values(sub, path + ".")) out.push_back(std::move(e));
      }
    }
  }
  return out;
}

}  // namespace

std::vector<ConfigError> ExperimentFile::load(const std::string& path) {
  file_ = path;
  // A huge file is a mistake (a million obstacles would run until killed),
  // and a device or a pipe would be read forever or block.
  std::string text;
  if (auto why = util::read_input_file(path, kMaxExperimentFileBytes, "an experiment file", &text); !why.empty()) {
    return {{path, 0, 0, "", why}};
  }
  return parse(text, path);
}

std::vector<ConfigError> ExperimentFile::parse(const std::string& text, const std::string& file) {
  file_ = file;
  impl_ = std::make_unique<Impl>();
  exp_.Clear();
  std::vector<ConfigError> errors;
  Collector collector(file_, &errors);
  TextFormat::Parser parser;
  parser.RecordErrorsTo(&collector);
  parser.WriteLocationsTo(&impl_->tree);
  if (!parser.ParseFromString(text, &exp_)) {
    if (errors.empty()) errors.push_back({file_, 0, 0, "", "cannot parse"});
    return errors;
  }

  // An enum given a number it does not name (proto3 keeps it) would run as
  // the default: refused.
  for (const auto& [field, value] : unknown_enum_values(exp_, "")) {
    errors.push_back(error_at(field, "is " + std::to_string(value) + ", which names no value of it"));
  }

  // Each field's own range. Cross-field checks against defaults (such as
  // tau min <= max when only one is given) happen where the defaults live.
  auto check = [&](bool ok, const std::string& field, const std::string& reason) {
    if (!ok) errors.push_back(error_at(field, reason));
  };
  auto finite = [](double v) { return std::isfinite(v); };
  auto prob = [&](bool has, double v, const std::string& field) {
    check(!has || (finite(v) && v >= 0.0 && v <= 1.0), field,
          "must be a probability in [0, 1] (got " + std::to_string(v) + ")");
  };
  auto positive = [&](bool has, double v, const std::string& field) {
    check(!has || (finite(v) && v > 0.0), field, "must be > 0 (got " + std::to_string(v) + ")");
  };
  // Lengths and speeds of this world: positive and at most `max` (a body
  // faster than 1e300 units a tick, or an arena of 1e300, runs nothing).
  auto length = [&](bool has, double v, double max, const std::string& field) {
    check(!has || (finite(v) && v > 0.0 && v <= max), field,
          "must be in (0, " + compact(max) + "] (got " + compact(v) + ")");
  };
  // Tick counts that end within any run we can make.
  auto ticks_within = [&](bool has, uint64_t v, uint64_t max, const std::string& field) {
    check(!has || (v >= 1 && v <= max), field,
          "must be in [1, " + std::to_string(max) + "] ticks (got " + std::to_string(v) + ")");
  };
  const auto& e = exp_;
  // The name is a folder under runs/: one path component of plain characters.
  check(!e.has_name() || run_name_is_plain(e.name()), "name",
        "must be 1-100 letters, digits, '-', '_' or '.', not starting with '.' (it names the "
        "run's folder under runs/)");
  check(!e.has_ticks() || e.ticks() >= 1, "ticks", "must be >= 1");
  check(!e.has_robots() || (e.robots() >= 1 && e.robots() <= 1000), "robots",
        "must be in [1, 1000] (got " + std::to_string(e.robots()) + ")");
  for (int i = 0; i < e.seasons_size(); ++i) {
    check(e.seasons(i) >= 1 && e.seasons(i) <= 3, "seasons",
          "each season must be 1, 2 or 3 (got " + std::to_string(e.seasons(i)) + ")");
  }
  if (e.has_arena()) {
    const auto& a = e.arena();
    length(a.has_width(), a.width(), 1e5, "arena.width");
    length(a.has_height(), a.height(), 1e5, "arena.height");
    for (const auto& b : a.obstacle()) {
      check(finite(b.min_x() + b.min_y() + b.max_x() + b.max_y()) && b.min_x() < b.max_x() &&
                b.min_y() < b.max_y(),
            "arena.obstacle", "needs min_x < max_x and min_y < max_y");
    }
  }
  if (e.has_body()) {
    const auto& b = e.body();
    length(b.has_diameter(), b.diameter(), 1000, "body.diameter");
    length(b.has_max_speed(), b.max_speed(), 1000, "body.max_speed");
    check(!b.has_max_turn_deg() || (b.max_turn_deg() > 0 && b.max_turn_deg() <= 180),
          "body.max_turn_deg", "must be in (0, 180]");
    length(b.has_proximity_range(), b.proximity_range(), 1e5, "body.proximity_range");
    length(b.has_plant_ray_range(), b.plant_ray_range(), 1e5, "body.plant_ray_range");
    length(b.has_smell_range(), b.smell_range(), 1e5, "body.smell_range");
  }
  if (e.has_plants()) {
    const auto& p = e.plants();
    length(p.has_radius(), p.radius(), 1000, "plants.radius");
    for (auto [has, v, name] : {std::tuple{p.has_season1_count(), p.season1_count(), "plants.season1_count"},
                                std::tuple{p.has_season2_count(), p.season2_count(), "plants.season2_count"},
                                std::tuple{p.has_season3_count(), p.season3_count(), "plants.season3_count"}}) {
      check(!has || (v >= 1 && v <= 100000), name, "must be in [1, 100000]");
    }
  }
  if (e.has_tau()) {
    const auto& t = e.tau();
    ticks_within(t.has_fixed(), t.fixed(), kMaxTau, "tau.fixed");
    if (t.has_self_adaptive()) {
      const auto& s = t.self_adaptive();
      ticks_within(s.has_min(), s.min(), kMaxTau, "tau.self_adaptive.min");
      ticks_within(s.has_max(), s.max(), kMaxTau, "tau.self_adaptive.max");
      check(!(s.has_min() && s.has_max()) || s.min() <= s.max(), "tau.self_adaptive.max",
            "must be >= tau.self_adaptive.min");
    }
  }
  if (e.has_evolution()) {
    const auto& v = e.evolution();
    check(!v.has_mu() || (v.mu() >= 1 && v.mu() <= 100), "evolution.mu",
          "must be in [1, 100] (got " + std::to_string(v.mu()) + ")");
    prob(v.has_rho(), v.rho(), "evolution.rho");
    positive(v.has_sigma_floor(), v.sigma_floor(), "evolution.sigma_floor");
    check(!v.has_sigma_floor() || v.sigma_floor() < 1e30, "evolution.sigma_floor",
          "must be < 1e30");
    positive(v.has_sigma_max(), v.sigma_max(), "evolution.sigma_max");
    check(!v.has_sigma_max() || v.sigma_max() <= 1e30, "evolution.sigma_max", "must be <= 1e30");
    check(!v.has_weight_max() || (finite(v.weight_max()) && v.weight_max() >= 1 &&
                                  v.weight_max() <= 1e30),
          "evolution.weight_max", "must be in [1, 1e30] (the initial weights are U[0,1])");
    const bool floor_only = v.bounds() == proto::Evolution::FLOOR_ONLY;
    check(!(floor_only && (v.has_sigma_max() || v.has_weight_max())), "evolution.bounds",
          "FLOOR_ONLY has no sigma_max or weight_max; remove them or use BOUNDED");
    check(!v.has_x_tau_step() || (finite(v.x_tau_step()) && v.x_tau_step() >= 0),
          "evolution.x_tau_step", "must be >= 0");
  }
  if (e.has_newscast()) {
    const auto& n = e.newscast();
    check(!n.has_cache_size() || (n.cache_size() >= 1 && n.cache_size() <= 1000),
          "newscast.cache_size", "must be in [1, 1000]");
    ticks_within(n.has_period(), n.period(), kMaxTau, "newscast.period");
    ticks_within(n.has_reply_timeout(), n.reply_timeout(), kMaxTau, "newscast.reply_timeout");
  }
  if (e.has_radio()) {
    const auto& r = e.radio();
    prob(r.has_loss(), r.loss(), "radio.loss");
    prob(r.has_p_good_to_bad(), r.p_good_to_bad(), "radio.p_good_to_bad");
    prob(r.has_p_bad_to_good(), r.p_bad_to_good(), "radio.p_bad_to_good");
    prob(r.has_loss_in_good(), r.loss_in_good(), "radio.loss_in_good");
    prob(r.has_loss_in_bad(), r.loss_in_bad(), "radio.loss_in_bad");
    prob(r.has_duplicate(), r.duplicate(), "radio.duplicate");
    prob(r.has_reorder(), r.reorder(), "radio.reorder");
    check(!r.has_delay() || r.delay() <= 100000, "radio.delay",
          "must be at most 100000 ticks (got " + std::to_string(r.delay()) + ")");
    check(!r.has_reorder_max_ticks() || (r.reorder_max_ticks() >= 1 && r.reorder_max_ticks() <= 100000),
          "radio.reorder_max_ticks", "must be in [1, 100000]");
    check(!(r.reorder() > 0) || r.reorder_max_ticks() >= 1, "radio.reorder",
          "needs reorder_max_ticks >= 1 (how much longer a message is held)");
    for (const auto& p : r.partition()) {
      check(!p.has_groups() || (p.groups() >= 2 && p.groups() <= 1024), "radio.partition",
            "groups must be in [2, 1024] (got " + std::to_string(p.groups()) + ")");
      check(p.from_tick() < p.to_tick(), "radio.partition",
            "needs from_tick < to_tick (got " + std::to_string(p.from_tick()) + " and " +
                std::to_string(p.to_tick()) + ")");
    }
  }
  for (int i = 0; i < e.crash_size(); ++i) {
    const auto& c = e.crash(i);
    const auto check_crash = [&](bool ok, const std::string& field, const std::string& reason) {
      if (!ok) errors.push_back(error_at(field, reason, i));
    };
    check_crash(c.robots() >= 1, "crash.robots", "must be >= 1 (how many robots are killed)");
    check_crash(c.at_tick() >= 1, "crash.at_tick", "must be >= 1 (the tick the robots die)");
    check_crash(!c.has_restart_tick() || c.restart_tick() > c.at_tick(), "crash.restart_tick",
                "must be after at_tick (got " + std::to_string(c.restart_tick()) + " and " +
                    std::to_string(c.at_tick()) + "); leave it out for robots that stay dead");
  }
  if (e.has_output()) {
    const auto& o = e.output();
    check(!o.has_sample_step() || o.sample_step() >= 1, "output.sample_step", "must be >= 1 tick");
    check(!o.has_window() || o.window() >= 1, "output.window", "must be >= 1 tick");
  }
  return errors;
}

}  // namespace swarm::experiment
