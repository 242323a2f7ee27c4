#include "util/byte_reader.h"

#include "util/file_io.h"

#include <zstd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace swarm::util {
namespace fs = std::filesystem;
namespace {
constexpr size_t kPlainChunk = 1 << 16;
}  // namespace

ByteReader::~ByteReader() { close(); }

void ByteReader::close() {
  if (file_) std::fclose(file_);
  file_ = nullptr;
  ZSTD_freeDCtx(zstd_);
  zstd_ = nullptr;
}

std::string ByteReader::open(const std::string& path) {
  close();
  error_.clear();
  in_pos_ = in_end_ = frame_left_ = 0;
  const std::string zst = path + ".zst";
  std::error_code ec;
  const bool plain = fs::exists(path, ec), compressed = fs::exists(zst, ec);
  if (plain && compressed) {
    return path + " and " + zst + " both exist: remove the one that is not the run's";
  }
  if (!plain && !compressed) return path + ": no such file (nor " + zst + ")";
  path_ = plain ? path : zst;
  // A FIFO or a device would block or never end.
  if (auto why = input_file_problem(path_, UINT64_MAX, "a file of the run"); !why.empty()) return path_ + ": " + why;
  file_ = std::fopen(path_.c_str(), "rb");
  if (file_ == nullptr) return path_ + ": cannot read: " + std::strerror(errno);
  if (compressed) {
    zstd_ = ZSTD_createDCtx();
    if (zstd_ == nullptr) return path_ + ": cannot create a zstd decoder (out of memory)";
    in_.resize(ZSTD_DStreamInSize());
  }
  return "";
}

bool ByteReader::fill(std::string* out) {
  std::string& text_ = *out;
  if (file_ == nullptr) return false;
  if (zstd_ == nullptr) {
    const size_t old = text_.size();
    text_.resize(old + kPlainChunk);
    const size_t n = std::fread(text_.data() + old, 1, kPlainChunk, file_);
    text_.resize(old + n);
    if (n == 0 && std::ferror(file_)) error_ = path_ + ": read error: " + std::strerror(errno);
    return n > 0;
  }
  // Every pass of this loop reads input, takes input or yields output, or
  // ends: a damaged file cannot make it spin.
  for (;;) {
    bool at_eof = false;
    if (in_pos_ == in_end_) {
      in_end_ = std::fread(in_.data(), 1, in_.size(), file_);
      in_pos_ = 0;
      if (in_end_ == 0) {
        if (std::ferror(file_)) {
          error_ = path_ + ": read error: " + std::strerror(errno);
          return false;
        }
        at_eof = true;  // one more call: the decoder may hold output back
      }
    }
    const size_t old = text_.size();
    text_.resize(old + ZSTD_DStreamOutSize());
    ZSTD_inBuffer in{in_.data(), in_end_, in_pos_};
    ZSTD_outBuffer out{text_.data() + old, text_.size() - old, 0};
    const size_t taken_before = in_pos_;
    const size_t ret = ZSTD_decompressStream(zstd_, &out, &in);
    text_.resize(old + out.pos);
    if (ZSTD_isError(ret)) {
      error_ = path_ + ": not a valid zstd file (" + ZSTD_getErrorName(ret) +
               "); it is damaged, or not what swarm_run wrote";
      return false;
    }
    in_pos_ = in.pos;
    if (at_eof && out.pos == 0) {
      // With no input, ret is a hint for the next frame's header: whether
      // the file ended inside a frame is what the last real call said.
      if (frame_left_ != 0) {
        error_ = path_ +
                 ": ends inside a zstd frame (truncated: a run killed between checkpoints "
                 "leaves this; swarm_run --resume cuts it off)";
      }
      return false;
    }
    frame_left_ = ret;
    if (out.pos > 0) return true;
    if (in_pos_ == taken_before && in_pos_ < in_end_) {
      error_ = path_ + ": the zstd decoder made no progress; the file is damaged";
      return false;
    }
  }
}

}  // namespace swarm::util
