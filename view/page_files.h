#pragma once
// The page swarm_view serves (view/page/: index.html, view.js, view.css),
// built into the program (CMake writes page_files.cc from the files), so
// that it serves nothing from the disk and needs no install path.

#include <string_view>

namespace swarm::view {

struct PageFile {
  const char* path;  // as requested: "/", "/view.js"
  const char* type;  // its Content-Type
  std::string_view body;
};

// The file served at `path`, or null.
const PageFile* find_page_file(std::string_view path);

}  // namespace swarm::view
