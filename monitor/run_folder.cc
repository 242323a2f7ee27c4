#include "monitor/run_folder.h"

#include <filesystem>
#include <system_error>

#include "common/file_io.h"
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

RunFolderInfo inspect_run_folder(const std::string& dir) {
  RunFolderInfo info;
  std::string json;
  if (read_file(fs::path(dir) / kSummaryFile, &json)) {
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
  return info;
}

}  // namespace swarm::monitor
