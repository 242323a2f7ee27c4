#include "view/video.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "util/file_io.h"

extern char** environ;

namespace swarm::view {
namespace {

bool write_all(int fd, const uint8_t* p, size_t n) {
  while (n > 0) {
    const ssize_t k = ::write(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= size_t(k);
  }
  return true;
}

}  // namespace

Mp4Writer::~Mp4Writer() {
  if (pid_ < 0) return;
  if (fd_ >= 0) ::close(fd_);
  kill(pid_, SIGTERM);
  waitpid(pid_, nullptr, 0);
  std::remove((path_ + ".part").c_str());
  std::remove(log_.c_str());
}

std::string Mp4Writer::open(const std::string& path, int width, int height, int fps) {
  if (width % 2 || height % 2) return "--size: an mp4's width and height are even (H.264, yuv420p)";
  path_ = path;
  log_ = path + ".ffmpeg.log";
  width_ = width;
  height_ = height;
  const std::string size = std::to_string(width) + "x" + std::to_string(height), rate = std::to_string(fps);
  const std::string part = path + ".part";
  // -f mp4: the name's ".part" tells ffmpeg nothing.
  std::vector<std::string> args = {"ffmpeg", "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo",
                                   "-pix_fmt", "bgra", "-s", size, "-r", rate, "-i", "-", "-an", "-c:v", "libx264",
                                   "-preset", "veryfast", "-pix_fmt", "yuv420p", "-movflags", "+faststart",
                                   "-f", "mp4", part};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) return std::string("cannot make a pipe: ") + std::strerror(errno);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, pipe_fds[0], 0);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int rc = posix_spawnp(&pid_, "ffmpeg", &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(pipe_fds[0]);
  if (rc != 0) {
    ::close(pipe_fds[1]);
    pid_ = -1;
    return "cannot run ffmpeg (apt-get install ffmpeg): " + std::string(std::strerror(rc));
  }
  fd_ = pipe_fds[1];
  // A dead ffmpeg makes write() fail with EPIPE instead of killing us.
  signal(SIGPIPE, SIG_IGN);
  return "";
}

std::string Mp4Writer::write(const uint8_t* bgra, int stride) {
  const size_t row = size_t(width_) * 4;
  for (int y = 0; y < height_; ++y) {
    if (!write_all(fd_, bgra + size_t(y) * stride, row)) return "ffmpeg stopped: " + ffmpeg_said();
  }
  ++frames_;
  return "";
}

std::string Mp4Writer::close() {
  if (pid_ < 0) return "";
  ::close(fd_);
  fd_ = -1;
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
  const std::string part = path_ + ".part";
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string why = "ffmpeg failed: " + ffmpeg_said();
    std::remove(part.c_str());
    std::remove(log_.c_str());
    return why;
  }
  std::remove(log_.c_str());
  std::error_code ec;
  std::filesystem::rename(part, path_, ec);
  return ec ? path_ + ": " + ec.message() : "";
}

std::string Mp4Writer::ffmpeg_said() const {
  std::string text;
  if (!util::read_file(log_, &text) || text.empty()) return "(it said nothing)";
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  const auto nl = text.rfind('\n');
  return nl == std::string::npos ? text : text.substr(nl + 1);
}

}  // namespace swarm::view
