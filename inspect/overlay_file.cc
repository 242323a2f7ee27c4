#include "inspect/overlay_file.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "util/file_io.h"

namespace swarm::inspect {

std::string render_png(const std::string& in, const std::string& out) {
  const char* argv[] = {"dot", "-Tpng", in.c_str(), "-o", out.c_str(), nullptr};
  pid_t pid = 0;
  if (posix_spawnp(&pid, "dot", nullptr, nullptr, const_cast<char* const*>(argv), environ) != 0) {
    return "cannot run Graphviz's dot (apt-get install graphviz)";
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return "dot failed (exit " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")";
  }
  return "";
}

std::string write_overlay(const Views& v, std::string dot, const std::string& png) {
  std::string temp_dot;
  if (!png.empty() && dot.empty()) dot = temp_dot = png + ".dot";
  const std::filesystem::path path(dot);
  const std::string dir = path.has_parent_path() ? path.parent_path().string() : ".";
  if (auto why = util::write_file_atomically(dir, path.filename().string(), overlay_dot(v)); !why.empty()) {
    return why;
  }
  std::string why;
  if (!png.empty()) {
    if (auto e = render_png(dot, png); !e.empty()) why = "--png: " + e;
  }
  if (!temp_dot.empty()) std::remove(temp_dot.c_str());
  return why;
}

}  // namespace swarm::inspect
