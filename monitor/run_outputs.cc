#include "monitor/run_outputs.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "monitor/run_folder.h"

namespace swarm::monitor {
namespace fs = std::filesystem;

const char* evaluation_rows_name(EvaluationRows r) {
  switch (r) {
    case EvaluationRows::kAll: return "all";
    case EvaluationRows::kChildren: return "children";
    case EvaluationRows::kNone: return "none";
  }
  return "?";
}

bool parse_evaluation_rows(const std::string& name, EvaluationRows* out) {
  for (auto r : {EvaluationRows::kAll, EvaluationRows::kChildren, EvaluationRows::kNone}) {
    if (name == evaluation_rows_name(r)) {
      *out = r;
      return true;
    }
  }
  return false;
}

RunOutputs::~RunOutputs() { close(); }

std::string RunOutputs::timeseries_header() {
  std::string h =
      "tick,season,fitness,fitness_w,mean_tau,plants_per_tick,robots_present,"
      "mean_cache_fill,gossip_sent,gossip_received,gossip_rejected,evaluations";
  for (int b = 0; b < kTauBins; ++b) h += ",tau_" + tau_bin_label(b);
  return h + ",overlay_components,overlay_largest,overlay_min_in_degree,mean_item_age\n";
}

std::string RunOutputs::evaluations_header() {
  return "robot_id,tick,tau,fitness,plants,is_child,genome_id,parent_a,parent_b,"
         "genome_fitness,genome_evaluations,cache_fill\n";
}

std::string RunOutputs::open(const std::string& dir, const OutputDef& def, bool resume,
                             const OutputOffsets& at) {
  close();
  def_ = def;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return dir + ": cannot create folder: " + ec.message();
  const fs::path d(dir);
  auto err =
      timeseries_.open((d / kTimeseriesFile).string(), util::Compression::kNone, resume, at.timeseries);
  if (!err.empty()) return err;
  if (!resume) timeseries_.write(timeseries_header());
  dir_ = dir;
  resume_ = resume;
  view_at_ = at.view;
  if (!resume && def.view_every == 0) {
    if (auto why = util::remove_output_file((d / kViewFile).string()); !why.empty()) return why;
  }
  const std::string ev = (d / kEvaluationsFile).string();
  if (def.evaluations == EvaluationRows::kNone) return resume ? "" : util::remove_output_file(ev);
  err = evaluations_.open(ev, def.compress, resume, at.evaluations);
  if (!err.empty()) return err;
  if (!resume) evaluations_.write(evaluations_header());
  return "";
}

void RunOutputs::write_sample(const Sample& s) {
  if (!timeseries_.is_open()) return;
  char row[512];
  int n = std::snprintf(row, sizeof row, "%llu,%d,%.9g,%.9g,%.6g,%.6g,%u,%.4g,%llu,%llu,%llu,%llu",
                        static_cast<unsigned long long>(s.tick), s.season, s.fitness,
                        s.fitness_w, s.mean_tau, s.plants_per_tick, s.robots_present,
                        s.mean_cache_fill, static_cast<unsigned long long>(s.gossip_sent),
                        static_cast<unsigned long long>(s.gossip_received),
                        static_cast<unsigned long long>(s.gossip_rejected),
                        static_cast<unsigned long long>(s.evaluations));
  std::string line(row, static_cast<size_t>(n));
  for (uint32_t c : s.tau_hist) {
    n = std::snprintf(row, sizeof row, ",%u", c);
    line.append(row, static_cast<size_t>(n));
  }
  n = std::snprintf(row, sizeof row, ",%u,%u,%u,%.6g\n", s.overlay_components, s.overlay_largest,
                    s.overlay_min_in_degree, s.mean_item_age);
  line.append(row, static_cast<size_t>(n));
  timeseries_.write(line);
}

void RunOutputs::write_evaluation(const EvaluationReport& r) {
  if (!evaluations_.is_open()) return;
  if (def_.evaluations == EvaluationRows::kChildren && !r.is_child) return;
  // %.17g: fitness round-trips exactly, so two runs' files compare bit for bit.
  char row[512];
  const int n = std::snprintf(
      row, sizeof row, "%u,%llu,%u,%.17g,%u,%d,%llu,%llu,%llu,%.17g,%u,%u\n", r.robot_id,
      static_cast<unsigned long long>(r.tick), r.tau, r.fitness, r.plants, r.is_child ? 1 : 0,
      static_cast<unsigned long long>(r.genome_id), static_cast<unsigned long long>(r.parent_a),
      static_cast<unsigned long long>(r.parent_b), r.genome_fitness, r.genome_evaluations,
      r.cache_fill);
  evaluations_.write(std::string_view(row, static_cast<size_t>(n)));
}

std::string RunOutputs::open_view(const proto::ViewHeader& header) {
  return view_.open(dir_, util::Compression::kZstd, header, resume_, view_at_);
}

OutputOffsets RunOutputs::flush() { return {timeseries_.flush(), evaluations_.flush(), view_.flush()}; }

void RunOutputs::close() {
  timeseries_.close();
  evaluations_.close();
  view_.close();
}

}  // namespace swarm::monitor
