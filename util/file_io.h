#pragma once
// Whole files: reading one (config loading, the runner, the programs, the
// sweep and the report) and writing one atomically (summaries, checkpoints,
// report files), so that a reader or a crash never leaves half a file.

#include <cstdint>
#include <string>

namespace swarm::util {

// The whole file at `path` into `out`; false if it cannot be opened or read,
// or is no regular file (see input_file_problem).
bool read_file(const std::string& path, std::string* out);

// "" if `path` can be read as an input of the kind `what` ("an experiment
// file"); else why not, without the path: no such file, a folder, not a
// regular file (a device such as /dev/zero would be read forever, a FIFO
// with no writer blocks), or more than `max_bytes`.
std::string input_file_problem(const std::string& path, uint64_t max_bytes, const std::string& what);
// input_file_problem, then the whole file into `out`: "" or why not.
std::string read_input_file(const std::string& path, uint64_t max_bytes, const std::string& what, std::string* out);

// Writes `content` to dir/name through dir/name.tmp and a rename. "" on
// success, else what failed, naming the path.
std::string write_file_atomically(const std::string& dir, const std::string& name,
                                  const std::string& content);

// "" if files can be made in `dir` (made if missing); else why not, naming
// it. A program checks its output folders at start, not on its first write.
std::string check_writable_folder(const std::string& dir);

// Checkpoints: `payload` behind a header "swarm-checked 1 <FNV-1a 64 of the
// payload, 16 hex digits>\n", written atomically, so that a damaged file
// (flipped bits, a cut) is told from a good one instead of resumed.
std::string write_checked_file_atomically(const std::string& dir, const std::string& name,
                                          const std::string& payload);
// "" and the payload; else why not, naming the path: cannot read, no
// checksum (damaged, or written before checksums), or a wrong one.
std::string read_checked_file(const std::string& path, std::string* payload);

}  // namespace swarm::util
