#pragma once
// Reading a run's CSV file line by line, whether it was written plain
// (X.csv) or compressed (X.csv.zst, a sequence of zstd frames: see
// output_file.h), without holding the whole file in memory.

#include <string>

#include "util/byte_reader.h"

namespace swarm::util {

class LineReader {
 public:
  LineReader() = default;

  // Opens `path` if it exists, else `path` + ".zst". Both existing is an
  // error (which one is the run's?). "" on success, else a message naming
  // the file.
  std::string open(const std::string& path);
  // The next line, without its '\n', into `line`; `terminated` says whether
  // it ended with '\n' (a file being written may end inside a row). false
  // at the end of the file or on an error: then error() says which.
  bool next(std::string* line, bool* terminated = nullptr);
  // "" unless reading failed: names the file and what is wrong with it
  // (damaged, or ending inside a zstd frame).
  const std::string& error() const { return in_.error(); }
  // The file actually read (path or path.zst).
  const std::string& path() const { return in_.path(); }

 private:
  ByteReader in_;
  std::string text_;    // decoded bytes not yet returned as lines
  size_t text_pos_ = 0;
};

}  // namespace swarm::util
