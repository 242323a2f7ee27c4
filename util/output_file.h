#pragma once
// A file a run appends rows to, plain or zstd-compressed, that a resumed run
// truncates back to the offset its checkpoint recorded (docs/experiments.md).
//
// Compressed, the file is a sequence of complete zstd frames: flush() ends
// the current frame (ZSTD_e_end), so every offset it returns is a frame
// boundary. Resume truncates to such an offset and appends new frames;
// `zstd -d` and line_reader.h decode concatenated frames as one stream. A
// process killed between flushes leaves at most one unfinished frame at the
// end, which the next resume cuts off.

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

struct ZSTD_CCtx_s;

namespace swarm::util {

enum class Compression { kNone, kZstd };

// zstd's default level: rows 4.3x smaller for under 1% of a run's time
// (docs/tools.md has the measurements; level 9: 5.4x, ~2%).
inline constexpr int kZstdLevel = 3;

// "none", "zstd".
const char* compression_name(Compression c);
// false if `name` is neither.
bool parse_compression(const std::string& name, Compression* out);
// `path` as written: "" for none, ".zst" for zstd.
const char* compression_suffix(Compression c);

// Removes `path` and `path` + ".zst" if they exist: a fresh run's file that
// it will not write, or the other spelling of one it will. "" on success.
std::string remove_output_file(const std::string& path);

class OutputFile {
 public:
  OutputFile() = default;
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Opens `path` + compression_suffix(c). Fresh: first removes both
  // spellings (a stale evaluations.csv next to a new evaluations.csv.zst,
  // from a run redone with --force), so a reader never finds both. With
  // `resume`: truncates to `offset` and appends.
  // "" on success, else a message naming the file.
  // `level`: zstd's (util::kZstdLevel by default).
  std::string open(const std::string& path, Compression c, bool resume, uint64_t offset, int level = kZstdLevel);
  void write(std::string_view bytes);
  // Ends the current zstd frame (if any bytes went into it) and hands
  // everything to the OS. Returns the file's size: what a checkpoint records.
  uint64_t flush();
  void close();
  bool is_open() const { return file_ != nullptr; }

 private:
  void compress(bool end_frame);

  FILE* file_ = nullptr;
  ZSTD_CCtx_s* zstd_ = nullptr;  // null when plain
  std::string pending_;          // bytes not yet given to the compressor
  std::string out_;              // the compressor's output buffer
  bool frame_open_ = false;      // bytes went into the current frame
};

}  // namespace swarm::util
