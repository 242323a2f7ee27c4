#pragma once
// The live line of the distributed programs on stderr: rewritten in place
// once a second on a terminal, a plain line every 10 s otherwise (a log
// file), none with --quiet; every line also goes to the log.

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace swarm::util {

class ProgressLine {
 public:
  explicit ProgressLine(bool quiet)
      : quiet_(quiet), tty_(!quiet && isatty(STDERR_FILENO)), last_(Clock::now()) {}

  // Whether a line is due now (then call show()).
  bool due() const {
    return std::chrono::duration<double>(Clock::now() - last_).count() >= (tty_ ? 1.0 : 10.0);
  }
  void show(const std::string& line) {
    last_ = Clock::now();
    spdlog::info("{}", line);
    if (quiet_) return;
    if (tty_) std::fprintf(stderr, "\r%s\x1b[K", line.c_str());
    else std::fprintf(stderr, "%s\n", line.c_str());
  }
  // Ends the line in place, before a closing message.
  void end() {
    if (tty_) std::fprintf(stderr, "\n");
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool quiet_, tty_;
  Clock::time_point last_;
};

}  // namespace swarm::util
