// Throughput of the world step: the default world (50 robots, default arena)
// in season 2 (150 plants in patches), random motors pre-generated so the
// benchmark measures the world, not the motor RNG. Reports robot-ticks/s.
// Phase benchmarks time one phase on a state kept realistic by stepping.

#include <benchmark/benchmark.h>

#include <vector>

#include "core/rng.h"
#include "world_server/core.h"
#include "world_server/world.h"

namespace {

using swarm::Motor;
using swarm::world::World;
using swarm::world::WorldDef;

constexpr int kMotorTicks = 4096;  // pre-generated ticks of motors, reused cyclically

std::vector<Motor> make_motors(int robots, uint64_t seed) {
  swarm::Rng rng(seed, 9);
  std::vector<Motor> m(static_cast<size_t>(robots) * kMotorTicks);
  for (Motor& x : m) {
    x.left = static_cast<float>(rng.uniform(-2.0, 2.0));
    x.right = static_cast<float>(rng.uniform(-2.0, 2.0));
  }
  return m;
}

WorldDef bench_def(int season, int robots) {
  WorldDef def;
  def.robot_count = robots;
  def.schedule = {{0, season}};
  return def;
}

void run_world(benchmark::State& state, int season, int robots) {
  World w(bench_def(season, robots));
  const std::vector<Motor> motors = make_motors(robots, 1);
  // Warm up into a spread-out, collided state.
  for (int t = 0; t < 2000; ++t) {
    w.step(std::span<const Motor>(motors).subspan(static_cast<size_t>(t % kMotorTicks) * robots, robots));
  }
  uint64_t t = 0;
  for (auto _ : state) {
    w.step(std::span<const Motor>(motors).subspan(static_cast<size_t>(t % kMotorTicks) * robots, robots));
    benchmark::DoNotOptimize(w.sensors().data());
    ++t;
  }
  state.counters["robot_ticks_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * robots, benchmark::Counter::kIsRate);
}

void BM_StepDefaultSeason2(benchmark::State& state) { run_world(state, 2, 50); }
void BM_StepSeason1(benchmark::State& state) { run_world(state, 1, 50); }
void BM_StepSeason3(benchmark::State& state) { run_world(state, 3, 50); }
void BM_StepSeason2Robots(benchmark::State& state) { run_world(state, 2, static_cast<int>(state.range(0))); }

BENCHMARK(BM_StepDefaultSeason2);
BENCHMARK(BM_StepSeason1);
BENCHMARK(BM_StepSeason3);
BENCHMARK(BM_StepSeason2Robots)->Arg(200)->Arg(800);

// --- one phase at a time, on the internal core (season 2, 50 robots) ---

struct PhaseFixture {
  swarm::world::detail::Core core;
  std::vector<Motor> motors = make_motors(50, 2);
  uint64_t t = 0;
  PhaseFixture() {
    swarm::world::detail::init_core(core, bench_def(2, 50));
    for (int i = 0; i < 2000; ++i) full_step();
  }
  std::span<const Motor> next() {
    return std::span<const Motor>(motors).subspan(static_cast<size_t>(t++ % kMotorTicks) * 50, 50);
  }
  void full_step() {
    swarm::world::detail::apply_motors(core, next());
    swarm::world::detail::move_and_collide(core);
    swarm::world::detail::eat_and_respawn(core);
    swarm::world::detail::sense(core);
  }
};

void set_rate(benchmark::State& state) {
  state.counters["robot_ticks_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 50, benchmark::Counter::kIsRate);
}

void BM_PhaseMotorsMove(benchmark::State& state) {
  PhaseFixture f;
  for (auto _ : state) {
    swarm::world::detail::apply_motors(f.core, f.next());
    swarm::world::detail::move_and_collide(f.core);
  }
  set_rate(state);
}

void BM_PhaseEat(benchmark::State& state) {
  PhaseFixture f;
  for (auto _ : state) swarm::world::detail::eat_and_respawn(f.core);
  set_rate(state);
}

void BM_PhaseSense(benchmark::State& state) {
  PhaseFixture f;
  for (auto _ : state) {
    swarm::world::detail::sense(f.core);
    benchmark::DoNotOptimize(f.core.sensors.data());
  }
  set_rate(state);
}

BENCHMARK(BM_PhaseMotorsMove);
BENCHMARK(BM_PhaseEat);
BENCHMARK(BM_PhaseSense);

}  // namespace
