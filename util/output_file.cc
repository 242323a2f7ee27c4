#include "util/output_file.h"

#include <zstd.h>

#include <spdlog/spdlog.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace swarm::util {
namespace fs = std::filesystem;
namespace {

// Rows are handed to the compressor in chunks of this size: one call per
// row (~100 bytes) would cost more than the compression itself.
constexpr size_t kChunk = 1 << 17;

}  // namespace

const char* compression_name(Compression c) { return c == Compression::kZstd ? "zstd" : "none"; }

bool parse_compression(const std::string& name, Compression* out) {
  if (name == "none") *out = Compression::kNone;
  else if (name == "zstd") *out = Compression::kZstd;
  else return false;
  return true;
}

const char* compression_suffix(Compression c) { return c == Compression::kZstd ? ".zst" : ""; }

std::string remove_output_file(const std::string& path) {
  for (const std::string& p : {path, path + ".zst"}) {
    std::error_code ec;
    fs::remove(p, ec);
    if (ec) return p + ": cannot remove the old file: " + ec.message();
  }
  return "";
}

OutputFile::~OutputFile() { close(); }

std::string OutputFile::open(const std::string& base, Compression c, bool resume, uint64_t offset, int level) {
  close();
  const fs::path path = base + compression_suffix(c);
  std::error_code ec;
  if (resume) {
    const auto size = fs::file_size(path, ec);
    if (ec) return path.string() + ": cannot resume: " + ec.message();
    if (size < offset) {
      return path.string() + ": cannot resume: file is shorter (" + std::to_string(size) +
             " bytes) than its checkpoint says (" + std::to_string(offset) + ")";
    }
    fs::resize_file(path, offset, ec);
    if (ec) return path.string() + ": cannot truncate: " + ec.message();
    file_ = std::fopen(path.c_str(), "ab");
  } else {
    if (auto why = remove_output_file(base); !why.empty()) return why;
    file_ = std::fopen(path.c_str(), "wb");
  }
  if (file_ == nullptr) return path.string() + ": " + std::strerror(errno);
  if (c == Compression::kZstd) {
    zstd_ = ZSTD_createCCtx();
    if (zstd_ == nullptr) {
      close();
      return path.string() + ": cannot create a zstd compressor (out of memory)";
    }
    ZSTD_CCtx_setParameter(zstd_, ZSTD_c_compressionLevel, level);
    // 4 bytes a frame, and a damaged file is refused instead of misread.
    ZSTD_CCtx_setParameter(zstd_, ZSTD_c_checksumFlag, 1);
    out_.resize(ZSTD_CStreamOutSize());
  }
  return "";
}

void OutputFile::write(std::string_view bytes) {
  if (file_ == nullptr) return;
  if (zstd_ == nullptr) {
    std::fwrite(bytes.data(), 1, bytes.size(), file_);
    return;
  }
  pending_.append(bytes);
  if (pending_.size() >= kChunk) compress(false);
}

void OutputFile::compress(bool end_frame) {
  ZSTD_inBuffer in{pending_.data(), pending_.size(), 0};
  const ZSTD_EndDirective mode = end_frame ? ZSTD_e_end : ZSTD_e_continue;
  if (in.size > 0) frame_open_ = true;
  if (!frame_open_) return;  // no empty frames
  for (;;) {
    ZSTD_outBuffer out{out_.data(), out_.size(), 0};
    const size_t left = ZSTD_compressStream2(zstd_, &out, &in, mode);
    if (ZSTD_isError(left)) {  // only with a broken context: not expected
      spdlog::error("zstd: {}", ZSTD_getErrorName(left));
      break;
    }
    std::fwrite(out_.data(), 1, out.pos, file_);
    if (end_frame ? left == 0 : in.pos == in.size) break;
  }
  pending_.clear();
  if (end_frame) frame_open_ = false;
}

uint64_t OutputFile::flush() {
  if (file_ == nullptr) return 0;
  if (zstd_ != nullptr) compress(true);
  std::fflush(file_);
  return static_cast<uint64_t>(std::ftell(file_));
}

void OutputFile::close() {
  if (file_ == nullptr) return;
  flush();
  std::fclose(file_);
  file_ = nullptr;
  ZSTD_freeCCtx(zstd_);
  zstd_ = nullptr;
  pending_.clear();
  frame_open_ = false;
}

}  // namespace swarm::util
