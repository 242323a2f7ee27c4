#pragma once
// swarm_inspect's recordings (idl/recording.proto): length-delimited
// protobuf records, a header first, then one record per sample with its
// CDR bytes. The writer flushes on request (the recorder does after every
// poll), so a recorder killed mid-run leaves a file whose complete records
// all read back; the reader says where a file breaks off or goes wrong.
// Pure: files only.

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "recording.pb.h"

namespace google::protobuf::io {
class FileInputStream;
}

namespace swarm::inspect {

// The samples' CDR is as the wire types of idl/swarm_dds.idl were when
// recorded, so a change of their layout is a new format (an older
// recording would replay garbled, so it is refused): 2 when swarm_gossip's
// destination became its first field, 3 when genomes carried their
// lineage, robot stats the robot's mind, and swarm_view the arena.
inline constexpr const char* kRecordingFormat = "swarm_inspect recording 3";

class RecordWriter {
 public:
  // "" or the reason (the file cannot be made).
  std::string open(const std::string& path, uint32_t domain, int64_t started_ns,
                   const std::vector<std::string>& topics);
  std::string write(const std::string& topic, int64_t source_ns, int64_t received_ns,
                    const std::string& cdr);
  std::string flush();
  uint64_t samples() const { return samples_; }

 private:
  std::string path_;
  std::ofstream out_;
  uint64_t samples_ = 0;
};

class RecordReader {
 public:
  RecordReader();
  ~RecordReader();
  // Opens and reads the header: "" or "<file>: <why>".
  std::string open(const std::string& path);
  const proto::RecordHeader& header() const { return header_; }
  // The next sample: false at the end of the file, or with *why set
  // ("<file>: sample N: ...") when it breaks off or does not parse.
  bool next(proto::RecordedSample* out, std::string* why);

 private:
  std::string path_;
  int fd_ = -1;
  std::unique_ptr<google::protobuf::io::FileInputStream> in_;
  proto::RecordHeader header_;
  uint64_t record_ = 0;
};

}  // namespace swarm::inspect
