// world_demo: the world alone, driven by random motors. Prints progress to
// stderr and, at the end, throughput and totals. Thin main: flags, run, exit.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cerrno>
#include <cstring>
#include <algorithm>
#include <exception>
#include <string>
#include <vector>

#include "common/rng.h"
#include "world_server/world.h"

namespace {

constexpr const char* kUsage =
    "usage: world_demo [--ticks N] [--seed S] [--season K] [--robots N] [--help]\n"
    "  --ticks N    ticks to run (default 100000)\n"
    "  --seed S     world seed (default 1)\n"
    "  --season K   season 1, 2 or 3 all run long (default 2)\n"
    "  --robots N   number of robots (default 50)\n";

struct Flags {
  uint64_t ticks = 100000;
  uint64_t seed = 1;
  int season = 2;
  int robots = 50;
};

bool parse_u64(const char* s, uint64_t* out) {
  if (s == nullptr || *s == '\0' || *s == '-') return false;
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(s, &end, 10);
  if (errno != 0 || *end != '\0') return false;
  *out = v;
  return true;
}

// "" or what is wrong with the command line.
std::string parse(int argc, char** argv, Flags* f, bool* help) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      *help = true;
      return "";
    }
    if (a != "--ticks" && a != "--seed" && a != "--season" && a != "--robots") return "unknown flag '" + a + "'";
    if (i + 1 >= argc) return a + " needs a value";
    uint64_t v = 0;
    if (!parse_u64(argv[++i], &v)) return a + ": '" + argv[i] + "' is not a non-negative integer";
    if (a == "--ticks") f->ticks = v;
    if (a == "--seed") f->seed = v;
    if (a == "--season") {
      if (v < 1 || v > 3) return "--season must be 1, 2 or 3";
      f->season = static_cast<int>(v);
    }
    if (a == "--robots") {
      if (v < 1 || v > 100000) return "--robots must be in [1, 100000]";
      f->robots = static_cast<int>(v);
    }
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  Flags flags;
  bool help = false;
  if (const std::string why = parse(argc, argv, &flags, &help); !why.empty()) {
    std::fprintf(stderr, "world_demo: %s\n%s", why.c_str(), kUsage);
    return 2;
  }
  if (help) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  swarm::world::WorldDef def;
  def.seed = flags.seed;
  def.robot_count = flags.robots;
  def.schedule = {{0, flags.season}};
  if (const std::string why = swarm::world::validate(def); !why.empty()) {
    std::fprintf(stderr, "world_demo: %s\n", why.c_str());
    return 2;
  }
  try {
    swarm::world::World world(def);
    swarm::Rng motor_rng(flags.seed, swarm::Rng::kRobotStreamBase);
    const float vmax = static_cast<float>(def.body.max_speed);
    std::vector<swarm::Motor> motors(flags.robots);
    const uint64_t progress_every = std::max<uint64_t>(1, flags.ticks / 10);
    const auto t0 = std::chrono::steady_clock::now();
    for (uint64_t t = 0; t < flags.ticks; ++t) {
      for (swarm::Motor& m : motors) {
        m.left = static_cast<float>(motor_rng.uniform(-vmax, vmax));
        m.right = static_cast<float>(motor_rng.uniform(-vmax, vmax));
      }
      world.step(motors);
      if ((t + 1) % progress_every == 0 && t + 1 < flags.ticks) {
        std::fprintf(stderr, "world_demo: tick %llu/%llu, plants eaten %llu, collisions %llu\n",
                     static_cast<unsigned long long>(t + 1), static_cast<unsigned long long>(flags.ticks),
                     static_cast<unsigned long long>(world.total_plants_eaten()),
                     static_cast<unsigned long long>(world.total_collisions()));
      }
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double tps = secs > 0 ? static_cast<double>(flags.ticks) / secs : 0.0;
    std::printf("ticks %llu in %.3f s: %.0f ticks/s, %.0f robot-ticks/s (motor generation included)\n",
                static_cast<unsigned long long>(flags.ticks), secs, tps, tps * flags.robots);
    std::printf("plants eaten %llu, collisions %llu, state hash %016llx\n",
                static_cast<unsigned long long>(world.total_plants_eaten()),
                static_cast<unsigned long long>(world.total_collisions()),
                static_cast<unsigned long long>(world.state_hash()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "world_demo: %s\n", e.what());
    return 1;
  }
  return 0;
}
