// What one gossip message costs at the DDS edge: our conversion to and from
// the wire types, and a whole trip through Cyclone between two DdsRadio
// objects in one process (serialise, loopback UDP, deserialise, decode).
//   build/bench/dds/dds_bench
#include <benchmark/benchmark.h>

#include <chrono>
#include <random>
#include <thread>

#include "bench/gossip_fixture.h"
#include "dds/dds_convert.h"
#include "dds/dds_radio.h"
#include "robot_node/genome.h"

namespace swarm::dds {
namespace {

// A full newscast message: c = 20 items and the sender's own.
GossipMessage full_message(uint32_t from, uint32_t to) { return bench::request(from, to, 2, 20, 1000); }

void BM_GossipToAndFromWire(benchmark::State& state) {
  const GossipMessage m = full_message(0, 1);
  WireGossip wire;
  GossipMessage back;
  for (auto _ : state) {
    to_wire(m, &wire);
    back.items.clear();
    benchmark::DoNotOptimize(from_wire(wire.msg, GossipLimits{}, &back));
  }
  state.SetBytesProcessed(state.iterations() * 21 * 3 * robot::kGeneCount * sizeof(double));
}
BENCHMARK(BM_GossipToAndFromWire);

// One message from radio A to radio B, end to end, waited for by polling.
void BM_GossipThroughCyclone(benchmark::State& state) {
  std::random_device rd;
  const uint32_t domain = 150 + rd() % 40;
  RadioDef def;
  def.domain = domain;
  def.peers = {0, 1};
  DdsRadio a(0, def), b(1, def);
  const auto t0 = std::chrono::steady_clock::now();
  while (!(a.discovered() && b.discovered()) && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(10)) {
    std::this_thread::yield();
  }
  const GossipMessage m = full_message(0, 1);
  std::vector<GossipMessage> got;
  uint64_t lost = 0;
  for (auto _ : state) {
    got.clear();
    a.send(m, 0);
    const auto sent = std::chrono::steady_clock::now();
    while (got.empty()) {
      b.receive(1, 0, got);
      if (std::chrono::steady_clock::now() - sent > std::chrono::milliseconds(200)) {
        ++lost;
        break;
      }
    }
  }
  state.counters["lost"] = static_cast<double>(lost);
}
BENCHMARK(BM_GossipThroughCyclone)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
}  // namespace swarm::dds

BENCHMARK_MAIN();
