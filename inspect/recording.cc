#include "inspect/recording.h"

#include <fcntl.h>
#include <google/protobuf/io/zero_copy_stream_impl.h>
#include <google/protobuf/util/delimited_message_util.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "util/file_io.h"

namespace swarm::inspect {

using google::protobuf::util::ParseDelimitedFromZeroCopyStream;
using google::protobuf::util::SerializeDelimitedToOstream;

std::string RecordWriter::open(const std::string& path, uint32_t domain, int64_t started_ns,
                               const std::vector<std::string>& topics) {
  path_ = path;
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) return path + ": cannot write: " + std::strerror(errno);
  proto::RecordEntry e;
  auto* h = e.mutable_header();
  h->set_format(kRecordingFormat);
  h->set_domain(domain);
  h->set_started_ns(started_ns);
  for (const auto& t : topics) h->add_topics(t);
  if (!SerializeDelimitedToOstream(e, &out_)) return path + ": write failed";
  return flush();
}

std::string RecordWriter::write(const std::string& topic, int64_t source_ns, int64_t received_ns,
                                const std::string& cdr) {
  proto::RecordEntry e;
  auto* s = e.mutable_sample();
  s->set_topic(topic);
  s->set_source_ns(source_ns);
  s->set_received_ns(received_ns);
  s->set_cdr(cdr);
  if (!SerializeDelimitedToOstream(e, &out_)) return path_ + ": write failed";
  ++samples_;
  return "";
}

std::string RecordWriter::flush() {
  out_.flush();
  return out_ ? "" : path_ + ": write failed (disk full?)";
}

RecordReader::RecordReader() = default;

RecordReader::~RecordReader() {
  in_.reset();
  if (fd_ >= 0) ::close(fd_);
}

std::string RecordReader::open(const std::string& path) {
  path_ = path;
  // A FIFO or a device would block or never end.
  if (auto why = util::input_file_problem(path, UINT64_MAX, "a recording"); !why.empty()) return path + ": " + why;
  fd_ = ::open(path.c_str(), O_RDONLY);
  if (fd_ < 0) return path + ": cannot read: " + std::strerror(errno);
  in_ = std::make_unique<google::protobuf::io::FileInputStream>(fd_);
  proto::RecordEntry e;
  bool clean_eof = false;
  if (!ParseDelimitedFromZeroCopyStream(&e, in_.get(), &clean_eof) || !e.has_header()) {
    return path + ": not a swarm_inspect recording (no header)";
  }
  if (e.header().format() != kRecordingFormat) {
    return path + ": format '" + e.header().format() + "', expected '" + kRecordingFormat + "'";
  }
  header_ = e.header();
  return "";
}

bool RecordReader::next(proto::RecordedSample* out, std::string* why) {
  why->clear();
  proto::RecordEntry e;
  bool clean_eof = false;
  ++record_;
  if (!ParseDelimitedFromZeroCopyStream(&e, in_.get(), &clean_eof)) {
    if (!clean_eof) *why = path_ + ": sample " + std::to_string(record_) + ": broken off or corrupt";
    return false;
  }
  if (!e.has_sample()) {
    *why = path_ + ": sample " + std::to_string(record_) + ": not a sample record";
    return false;
  }
  *out = std::move(*e.mutable_sample());
  return true;
}

}  // namespace swarm::inspect
