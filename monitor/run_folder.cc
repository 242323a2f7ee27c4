#include "monitor/run_folder.h"

#include <charconv>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "util/file_io.h"
#include "monitor/summary.h"
#include "summary.pb.h"

namespace swarm::monitor {
namespace fs = std::filesystem;
namespace {

constexpr const char* kAdaptive = "adaptive";
constexpr const char* kFixedPrefix = "fixed-";

}  // namespace

std::string tau_label(bool self_adaptive, uint64_t fixed_tau) {
  return self_adaptive ? kAdaptive : kFixedPrefix + std::to_string(fixed_tau);
}

std::string tau_label(const std::string& tau) {
  return tau == kAdaptive ? tau : kFixedPrefix + tau;
}

uint64_t fixed_tau_of_label(const std::string& label) {
  if (label.rfind(kFixedPrefix, 0) != 0) return 0;
  const char* digits = label.data() + std::strlen(kFixedPrefix);
  uint64_t t = 0;
  const auto [p, ec] = std::from_chars(digits, label.data() + label.size(), t);
  return ec == std::errc() && p == label.data() + label.size() ? t : 0;
}

RunFolderInfo inspect_run_folder(const std::string& dir) {
  RunFolderInfo info;
  std::string json;
  if (util::read_file(fs::path(dir) / kSummaryFile, &json)) {
    proto::RunSummary s;
    if (from_json(json, &s).empty()) {
      info.ticks_planned = s.ticks_planned();
      if (s.complete()) {
        info.state = RunFolder::kComplete;
        return info;
      }
    }
  }
  std::error_code ec;
  if (fs::exists(fs::path(dir) / kCheckpointFile, ec)) info.state = RunFolder::kPartial;
  const std::string files[] = {kSummaryFile, kCheckpointFile, kTimeseriesFile, kEvaluationsFile,
                               std::string(kEvaluationsFile) + ".zst"};
  for (const std::string& f : files) {
    if (fs::exists(fs::path(dir) / f, ec)) info.has_run_files = true;
  }
  return info;
}

}  // namespace swarm::monitor
