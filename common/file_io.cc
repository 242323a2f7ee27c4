#include "common/file_io.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace swarm {

namespace fs = std::filesystem;

bool read_file(const std::string& path, std::string* out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return false;
  *out = ss.str();
  return true;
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

}  // namespace swarm
