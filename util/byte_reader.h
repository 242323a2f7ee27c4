#pragma once
// Reading a run's file whether it was written plain (X) or compressed
// (X.zst, a sequence of zstd frames: util/output_file.h), chunk by chunk,
// without holding the whole file in memory. util/line_reader.h reads lines
// through it, monitor/view_file.h records.

#include <cstdio>
#include <string>

struct ZSTD_DCtx_s;

namespace swarm::util {

class ByteReader {
 public:
  ByteReader() = default;
  ~ByteReader();
  ByteReader(const ByteReader&) = delete;
  ByteReader& operator=(const ByteReader&) = delete;

  // Opens `path` if it exists, else `path` + ".zst". Both existing is an
  // error (which one is the run's?). "" on success, else a message naming
  // the file.
  std::string open(const std::string& path);
  // Appends the next decoded bytes to `out`; false at the end of the file
  // or on an error: then error() says which.
  bool fill(std::string* out);
  // "" unless reading failed: names the file and what is wrong with it
  // (damaged, or ending inside a zstd frame).
  const std::string& error() const { return error_; }
  // The file actually read (path or path.zst).
  const std::string& path() const { return path_; }

 private:
  void close();

  FILE* file_ = nullptr;
  ZSTD_DCtx_s* zstd_ = nullptr;  // null when plain
  std::string path_;
  std::string error_;
  std::string in_;         // compressed bytes read from the file
  size_t in_pos_ = 0;      // how many of in_ the decoder took
  size_t in_end_ = 0;      // how many of in_ are valid
  size_t frame_left_ = 0;  // nonzero while inside a frame
};

}  // namespace swarm::util
