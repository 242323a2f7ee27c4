#pragma once
// A whole file as a string for test expectations: "" if it cannot be read,
// so that a missing file fails the comparison instead of the test.

#include <filesystem>
#include <string>

#include "util/file_io.h"

namespace swarm::test {

inline std::string slurp(const std::filesystem::path& p) {
  std::string text;
  return util::read_file(p.string(), &text) ? text : "";
}

}  // namespace swarm::test
