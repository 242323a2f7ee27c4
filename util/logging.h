#pragma once
// A program's log: info and above into its file (flushed at each line, so a
// killed process leaves its last words), warnings also on stderr.

#include <string>

namespace swarm::util {

// Makes the default logger write to `path` (its folder made) under `name`;
// if the file cannot be opened, says so on stderr and keeps logging to
// stderr.
void log_to_file(const std::string& path, const std::string& name);

}  // namespace swarm::util
