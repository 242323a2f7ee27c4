// End-to-end: the default 50-robot swarm in one process (world, robots with
// evolution and newscast over the in-memory radio, monitor without files).
// Reports lockstep ticks per second; the paper's simulator did ~1,100.
#include <benchmark/benchmark.h>

#include "launch/one_process.h"

namespace swarm::launch {
namespace {

experiment::Setup default_setup(int season) {
  experiment::ExperimentFile f;
  (void)f.parse("seasons: [" + std::to_string(season) + "]\n", "bench");
  experiment::Setup s;
  (void)experiment::make_setup(f, &s);
  return s;
}

void BM_SwarmTick(benchmark::State& state) {
  OneProcessSwarm swarm(default_setup(static_cast<int>(state.range(0))), nullptr);
  // Warm up past the first evaluations so caches are full and every robot
  // runs its steady-state path.
  for (int i = 0; i < 5000; ++i) swarm.step();
  for (auto _ : state) swarm.step();
  state.counters["ticks_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["robot_ticks_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * swarm.robot_count(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SwarmTick)->Arg(1)->Arg(2)->Arg(3)->ArgName("season")->MinTime(2.0);

}  // namespace
}  // namespace swarm::launch
