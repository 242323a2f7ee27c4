#pragma once
// Reading a run's CSV file line by line, whether it was written plain
// (X.csv) or compressed (X.csv.zst, a sequence of zstd frames: see
// output_file.h), without holding the whole file in memory.

#include <cstdint>
#include <cstdio>
#include <string>

struct ZSTD_DCtx_s;

namespace swarm::util {

class LineReader {
 public:
  LineReader() = default;
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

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
  const std::string& error() const { return error_; }
  // The file actually read (path or path.zst).
  const std::string& path() const { return path_; }

 private:
  // Appends the next decoded bytes to text_; false at the end or on error.
  bool fill();
  void close();

  FILE* file_ = nullptr;
  ZSTD_DCtx_s* zstd_ = nullptr;  // null when plain
  std::string path_;
  std::string error_;
  std::string in_;      // compressed bytes read from the file
  size_t in_pos_ = 0;   // how many of in_ the decoder took
  size_t in_end_ = 0;   // how many of in_ are valid
  std::string text_;    // decoded bytes not yet returned as lines
  size_t text_pos_ = 0;
  size_t frame_left_ = 0;  // nonzero while inside a frame
};

}  // namespace swarm::util
