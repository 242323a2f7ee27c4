#pragma once
// A run's view file, <run>/view.pb.zst (a plain view.pb reads too): the
// arena (core/arena_view.h) every N ticks of a one-process run, a header
// first (idl/view.proto). The writer appends records to a util::OutputFile,
// so a checkpoint's offset ends a record (and a zstd frame) and a resumed
// run truncates to it; the reader streams a file of any size and says where
// one is cut, damaged or not a view file.
// Its codec (ArenaView <-> proto::ViewFrame) is here, the one home of the
// view's protobuf form.

#include <cstdint>
#include <string>

#include "core/arena_view.h"
#include "util/byte_reader.h"
#include "util/output_file.h"
#include "view.pb.h"

namespace swarm::monitor {

inline constexpr const char* kViewFile = "view.pb";
// A change of idl/view.proto that old readers would misread is a new format.
inline constexpr const char* kViewFormat = "swarm view 1";
// Floats compress slowly and little: zstd's fastest level costs the run
// about what level 3 does on text rows.
inline constexpr int kViewZstdLevel = 1;

void save_view(const ArenaView& v, proto::ViewFrame* out);
// The frame's shape is not in it: the header's is given.
ArenaView load_view(const proto::ViewFrame& in, const ArenaShape& shape);
void save_shape(const ArenaShape& s, proto::ViewShape* out);
ArenaShape load_shape(const proto::ViewShape& in);

class ViewWriter {
 public:
  // Opens <dir>/view.pb (+ ".zst" when compressed) fresh, with `header`
  // (its format set here), or, with `resume`, truncates it to `offset` and
  // appends. "" on success, else a message naming the file.
  std::string open(const std::string& dir, util::Compression c, proto::ViewHeader header, bool resume,
                   uint64_t offset);
  void write(const ArenaView& v);
  // As util::OutputFile::flush: the offset a checkpoint records.
  uint64_t flush() { return file_.flush(); }
  void close() { file_.close(); }
  bool is_open() const { return file_.is_open(); }

 private:
  void write_record(const proto::ViewRecord& r);
  util::OutputFile file_;
  proto::ViewRecord record_;  // kept: its buffers are reused frame to frame
  std::string bytes_;
};

class ViewReader {
 public:
  // Opens <path> (a run folder's view.pb or view.pb.zst, given as either
  // spelling or as the folder) and reads the header: "" or "<file>: <why>".
  std::string open(const std::string& path);
  const proto::ViewHeader& header() const { return header_; }
  const ArenaShape& shape() const { return shape_; }
  // The next frame: false at the end of the file, or with *why set
  // ("<file>: frame N: ...") when the file is cut, damaged or holds what
  // is not a frame.
  bool next(ArenaView* out, std::string* why);

 private:
  // One record's bytes: false at a clean end (*why empty) or on a fault.
  bool next_record(proto::ViewRecord* out, std::string* why);
  bool need(size_t n);  // at least n bytes buffered; false at the end

  util::ByteReader in_;
  std::string buf_;
  size_t pos_ = 0;
  uint64_t frames_ = 0;
  proto::ViewHeader header_;
  ArenaShape shape_;
};

}  // namespace swarm::monitor
