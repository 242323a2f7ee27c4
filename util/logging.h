#pragma once
// A program's log: info and above into its file (flushed at each line, so a
// killed process leaves its last words), warnings also on stderr.

#include <string>

namespace swarm::util {

// Makes the default logger write to `path` (its folder made) under `name`:
// "" or why the file cannot be written (the program's start then fails:
// a run whose log is lost is not what was asked for).
std::string log_to_file(const std::string& path, const std::string& name);

}  // namespace swarm::util
