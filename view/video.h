#pragma once
// An mp4 made by Debian's ffmpeg, fed raw frames on a pipe (H.264, yuv420p:
// what every player plays). The file appears only when the video is
// complete: ffmpeg writes PATH.part, renamed at close().

#include <sys/types.h>

#include <cstdint>
#include <string>

namespace swarm::view {

class Mp4Writer {
 public:
  Mp4Writer() = default;
  ~Mp4Writer();  // an unclosed video is abandoned: ffmpeg ended, PATH.part removed
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;

  // Starts ffmpeg for frames of width x height (both even) at `fps`.
  // "" or why not.
  std::string open(const std::string& path, int width, int height, int fps);
  // One frame: height rows of `stride` bytes, B G R A. "" or why not
  // (ffmpeg ended early: its message).
  std::string write(const uint8_t* bgra, int stride);
  // Ends the stream, waits for ffmpeg and renames the file. "" or why not.
  std::string close();
  uint64_t frames() const { return frames_; }

 private:
  std::string ffmpeg_said() const;
  std::string path_, log_;
  int width_ = 0, height_ = 0;
  int fd_ = -1;
  pid_t pid_ = -1;
  uint64_t frames_ = 0;
};

}  // namespace swarm::view
