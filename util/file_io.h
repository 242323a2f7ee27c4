#pragma once
// Whole files: reading one (config loading, the runner, the programs, the
// sweep and the report) and writing one atomically (summaries, checkpoints,
// report files), so that a reader or a crash never leaves half a file.

#include <string>

namespace swarm::util {

// The whole file at `path` into `out`; false if it cannot be opened or read.
bool read_file(const std::string& path, std::string* out);

// Writes `content` to dir/name through dir/name.tmp and a rename. "" on
// success, else what failed, naming the path.
std::string write_file_atomically(const std::string& dir, const std::string& name,
                                  const std::string& content);

// Checkpoints: `payload` behind a header "swarm-checked 1 <FNV-1a 64 of the
// payload, 16 hex digits>\n", written atomically, so that a damaged file
// (flipped bits, a cut) is told from a good one instead of resumed.
std::string write_checked_file_atomically(const std::string& dir, const std::string& name,
                                          const std::string& payload);
// "" and the payload; else why not, naming the path: cannot read, no
// checksum (damaged, or written before checksums), or a wrong one.
std::string read_checked_file(const std::string& path, std::string* payload);

}  // namespace swarm::util
