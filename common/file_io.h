#pragma once
// Reading a whole file, shared by config loading, the runner, the mains,
// the sweep and the report.

#include <fstream>
#include <sstream>
#include <string>

namespace swarm {

// The whole file at `path` into `out`; false if it cannot be opened or read.
inline bool read_file(const std::string& path, std::string* out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return false;
  *out = ss.str();
  return true;
}

}  // namespace swarm
