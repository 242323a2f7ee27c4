#include "monitor/run_folder.h"

#include <filesystem>
#include <system_error>

#include "common/file_io.h"
#include "monitor/summary.h"
#include "summary.pb.h"

namespace swarm::monitor {
namespace fs = std::filesystem;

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
