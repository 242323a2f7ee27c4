// The floor of any one-process-per-robot lockstep on this machine, with no
// DDS at all: a world process and N robot processes over plain loopback UDP.
// Each tick the world sends every robot the frame (one datagram per robot, as
// Cyclone does with unicast), each robot answers with a small motor datagram,
// and the world waits for all N answers before the next tick. What this
// prints bounds what the distributed swarm can reach here: Cyclone adds its
// own work on top of exactly these sends, receives and wake-ups.
//   build/bench/distributed/udp_lockstep [--robots 50] [--ticks 20000] [--frame-bytes 2553]
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "util/flags.h"
#include "util/text.h"

namespace {

constexpr const char* kUsage = R"(usage: udp_lockstep [--robots N] [--ticks T] [--frame-bytes B]

Lockstep over plain loopback UDP, one process per robot: a tick is one frame
datagram of B bytes to each of N robot processes and N motor datagrams back.
Prints ticks/s. Defaults: 50 robots, 20000 ticks, 2553 bytes (the distributed
swarm's Frame on the wire with 50 robots).
)";

struct Motor {
  uint64_t tick;
  uint32_t robot;
  float wheels[2];
};

int bound_socket(sockaddr_in* addr) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return -1;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  if (bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) < 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(addr), &len) < 0) {
    close(fd);
    return -1;
  }
  return fd;
}

// A robot: answer every frame with its motor until the frame says stop.
[[noreturn]] void robot(int fd, uint32_t id, const sockaddr_in& world, size_t frame_bytes) {
  std::vector<char> buf(frame_bytes + 64);
  for (;;) {
    const ssize_t n = recv(fd, buf.data(), buf.size(), 0);
    if (n < static_cast<ssize_t>(sizeof(uint64_t))) _exit(1);
    uint64_t tick;
    std::memcpy(&tick, buf.data(), sizeof tick);
    if (tick == UINT64_MAX) _exit(0);
    Motor m{tick, id, {0.5f, -0.5f}};
    if (sendto(fd, &m, sizeof m, 0, reinterpret_cast<const sockaddr*>(&world), sizeof world) < 0) {
      _exit(1);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  swarm::util::Flags flags({"robots", "ticks", "frame-bytes"}, {});
  if (auto why = flags.parse(argc, argv); !why.empty()) {
    std::fprintf(stderr, "udp_lockstep: %s\n%s", why.c_str(), kUsage);
    return 2;
  }
  if (flags.help()) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  uint64_t robots = 0, ticks = 0, frame_bytes = 0;
  if (!swarm::util::parse_u64(flags.get("robots", "50"), &robots) || robots < 1 || robots > 500 ||
      !swarm::util::parse_u64(flags.get("ticks", "20000"), &ticks) || ticks < 1 ||
      !swarm::util::parse_u64(flags.get("frame-bytes", "2553"), &frame_bytes) || frame_bytes < 8 ||
      frame_bytes > 60000) {
    std::fprintf(stderr, "udp_lockstep: --robots in [1, 500], --ticks >= 1, --frame-bytes in [8, 60000]\n");
    return 2;
  }

  sockaddr_in world_addr{};
  const int world_fd = bound_socket(&world_addr);
  if (world_fd < 0) {
    std::perror("udp_lockstep: world socket");
    return 1;
  }
  std::vector<sockaddr_in> robot_addr(robots);
  std::vector<pid_t> pids;
  for (uint32_t i = 0; i < robots; ++i) {
    const int fd = bound_socket(&robot_addr[i]);
    if (fd < 0) {
      std::perror("udp_lockstep: robot socket");
      for (pid_t p : pids) kill(p, SIGKILL);
      return 1;
    }
    const pid_t pid = fork();
    if (pid == 0) {
      close(world_fd);
      robot(fd, i, world_addr, frame_bytes);
    }
    close(fd);
    if (pid < 0) {
      std::perror("udp_lockstep: fork");
      for (pid_t p : pids) kill(p, SIGKILL);
      return 1;
    }
    pids.push_back(pid);
  }

  // A lost datagram (loopback drops only on a full buffer) must not hang us.
  timeval timeout{2, 0};
  setsockopt(world_fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  std::vector<char> frame(frame_bytes, 0);
  std::vector<uint8_t> answered(robots);
  auto send_all = [&](uint64_t tick) {
    std::memcpy(frame.data(), &tick, sizeof tick);
    for (const sockaddr_in& a : robot_addr) {
      sendto(world_fd, frame.data(), frame.size(), 0, reinterpret_cast<const sockaddr*>(&a), sizeof a);
    }
  };
  const auto t0 = std::chrono::steady_clock::now();
  uint64_t stray = 0;
  for (uint64_t t = 0; t < ticks; ++t) {
    send_all(t);
    std::fill(answered.begin(), answered.end(), 0);
    for (uint64_t got = 0; got < robots;) {
      Motor m{};
      const ssize_t n = recv(world_fd, &m, sizeof m, 0);
      if (n < 0) {
        std::fprintf(stderr, "udp_lockstep: no motor for 2 s at tick %llu (%llu of %llu answered)\n",
                     static_cast<unsigned long long>(t), static_cast<unsigned long long>(got),
                     static_cast<unsigned long long>(robots));
        for (pid_t p : pids) kill(p, SIGKILL);
        for (pid_t p : pids) waitpid(p, nullptr, 0);
        return 1;
      }
      if (n != sizeof m || m.tick != t || m.robot >= robots ||
          answered[m.robot]) {
        ++stray;
        continue;
      }
      answered[m.robot] = 1;
      ++got;
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  send_all(UINT64_MAX);
  int failed = 0;
  for (pid_t p : pids) {
    int st = 0;
    if (waitpid(p, &st, 0) != p || !WIFEXITED(st) || WEXITSTATUS(st) != 0) ++failed;
  }
  std::printf("udp_lockstep: %llu robots, %llu ticks in %.2f s: %.0f ticks/s (frame %llu B, stray %llu)\n",
              static_cast<unsigned long long>(robots), static_cast<unsigned long long>(ticks), s,
              ticks / s, static_cast<unsigned long long>(frame_bytes),
              static_cast<unsigned long long>(stray));
  return failed == 0 ? 0 : 1;
}
