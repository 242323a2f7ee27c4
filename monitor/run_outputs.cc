#include "monitor/run_outputs.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace swarm::monitor {
namespace fs = std::filesystem;

namespace {

std::string open_one(const fs::path& path, const std::string& header, bool resume,
                     uint64_t offset, FILE** out) {
  if (resume) {
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    if (ec) return path.string() + ": cannot resume: " + ec.message();
    if (size < offset) {
      return path.string() + ": cannot resume: file is shorter (" + std::to_string(size) +
             " bytes) than its checkpoint says (" + std::to_string(offset) + ")";
    }
    fs::resize_file(path, offset, ec);
    if (ec) return path.string() + ": cannot truncate: " + ec.message();
    *out = std::fopen(path.c_str(), "ab");
  } else {
    *out = std::fopen(path.c_str(), "wb");
    if (*out) std::fputs(header.c_str(), *out);
  }
  if (*out == nullptr) return path.string() + ": " + std::strerror(errno);
  return "";
}

}  // namespace

RunOutputs::~RunOutputs() { close(); }

std::string RunOutputs::timeseries_header() {
  std::string h =
      "tick,season,fitness,fitness_w,mean_tau,plants_per_tick,robots_present,"
      "mean_cache_fill,gossip_sent,gossip_received,gossip_rejected,evaluations";
  for (int b = 0; b < kTauBins; ++b) h += ",tau_" + tau_bin_label(b);
  return h + "\n";
}

std::string RunOutputs::evaluations_header() {
  return "robot_id,tick,tau,fitness,plants,is_child,genome_id,parent_a,parent_b,"
         "genome_fitness,genome_evaluations,cache_fill\n";
}

std::string RunOutputs::open(const std::string& dir, bool resume, const OutputOffsets& at) {
  close();
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return dir + ": cannot create folder: " + ec.message();
  auto err = open_one(fs::path(dir) / "timeseries.csv", timeseries_header(), resume,
                      at.timeseries, &timeseries_);
  if (!err.empty()) return err;
  return open_one(fs::path(dir) / "evaluations.csv", evaluations_header(), resume,
                  at.evaluations, &evaluations_);
}

void RunOutputs::write_sample(const Sample& s) {
  if (!timeseries_) return;
  std::fprintf(timeseries_, "%llu,%d,%.9g,%.9g,%.6g,%.6g,%u,%.4g,%llu,%llu,%llu,%llu",
               static_cast<unsigned long long>(s.tick), s.season, s.fitness, s.fitness_w,
               s.mean_tau, s.plants_per_tick, s.robots_present, s.mean_cache_fill,
               static_cast<unsigned long long>(s.gossip_sent),
               static_cast<unsigned long long>(s.gossip_received),
               static_cast<unsigned long long>(s.gossip_rejected),
               static_cast<unsigned long long>(s.evaluations));
  for (uint32_t c : s.tau_hist) std::fprintf(timeseries_, ",%u", c);
  std::fputc('\n', timeseries_);
}

void RunOutputs::write_evaluation(const EvaluationReport& r) {
  if (!evaluations_) return;
  // %.17g: fitness round-trips exactly, so two runs' files compare bit for bit.
  std::fprintf(evaluations_, "%u,%llu,%u,%.17g,%u,%d,%llu,%llu,%llu,%.17g,%u,%u\n", r.robot_id,
               static_cast<unsigned long long>(r.tick), r.tau, r.fitness, r.plants,
               r.is_child ? 1 : 0, static_cast<unsigned long long>(r.genome_id),
               static_cast<unsigned long long>(r.parent_a),
               static_cast<unsigned long long>(r.parent_b), r.genome_fitness,
               r.genome_evaluations, r.cache_fill);
}

OutputOffsets RunOutputs::flush() {
  OutputOffsets o;
  if (timeseries_) {
    std::fflush(timeseries_);
    o.timeseries = static_cast<uint64_t>(std::ftell(timeseries_));
  }
  if (evaluations_) {
    std::fflush(evaluations_);
    o.evaluations = static_cast<uint64_t>(std::ftell(evaluations_));
  }
  return o;
}

void RunOutputs::close() {
  if (timeseries_) std::fclose(timeseries_);
  if (evaluations_) std::fclose(evaluations_);
  timeseries_ = evaluations_ = nullptr;
}

std::string write_file_atomically(const std::string& dir, const std::string& name,
                                  const std::string& content) {
  const fs::path final_path = fs::path(dir) / name;
  const fs::path tmp = fs::path(dir) / (name + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return tmp.string() + ": cannot write";
    out << content;
    out.flush();
    if (!out) return tmp.string() + ": write failed";
  }
  std::error_code ec;
  fs::rename(tmp, final_path, ec);
  if (ec) return final_path.string() + ": cannot rename: " + ec.message();
  return "";
}

}  // namespace swarm::monitor
