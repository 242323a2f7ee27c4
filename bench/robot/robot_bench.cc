// Micro benchmarks of a robot's mind (docs/robot.md has the numbers).
//   BM_ControllerStep        one forward pass of the 42-weight network
//   BM_ControllerBatch       50 robots' forward passes through one ControllerBatch
//                            (as the one-process swarm does each tick), per robot
//   BM_RobotTick             one Robot::step with a full cache, evaluation ends
//                            amortised (self-adaptive tau, and fixed tau 64)
//   BM_SwarmRobotTick        one Robot::step inside 20 gossiping robots over
//                            InMemoryRadio: everything, newscast traffic included
//   BM_NewscastMerge         one request handled by a node with a full cache:
//                            validate, build the reply, merge 21 items (c=20, mu=3)

#include <benchmark/benchmark.h>

#include <memory>
#include <optional>
#include <vector>

#include "bench/gossip_fixture.h"
#include "core/radio_memory.h"
#include "core/rng.h"
#include "robot_node/controller.h"
#include "robot_node/genome.h"
#include "robot_node/newscast.h"
#include "robot_node/robot.h"

namespace swarm::robot {
namespace {

using bench::population;
using bench::request;

Sensors sensors(Rng& rng) {
  Sensors s;
  for (float& v : s) v = static_cast<float>(rng.uniform());
  return s;
}

void BM_ControllerStep(benchmark::State& state) {
  Rng rng(1, 1);
  Controller c(2.0);
  c.set_weights(random_genes(EvolutionDef{}, rng));
  std::vector<Sensors> in(256);
  for (auto& s : in) s = sensors(rng);
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c.act(in[k++ & 255]));
  }
}
BENCHMARK(BM_ControllerStep);

void BM_ControllerBatch(benchmark::State& state) {
  constexpr int kRobots = 50;
  Rng rng(1, 1);
  std::vector<Controller> cs(kRobots);
  std::vector<Sensors> in(kRobots);
  std::vector<const Controller*> cp;
  std::vector<const Sensors*> sp;
  for (int i = 0; i < kRobots; ++i) {
    cs[i].set_weights(random_genes(EvolutionDef{}, rng));
    in[i] = sensors(rng);
    cp.push_back(&cs[i]);
    sp.push_back(&in[i]);
  }
  std::vector<Motor> out(kRobots);
  ControllerBatch batch;
  for (auto _ : state) {
    batch.act(cp, sp, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kRobots);
}
BENCHMARK(BM_ControllerBatch);

// Delivers one prepared message, then nothing; swallows (and counts) what the
// robot sends, so its requests cost what a real radio keeps but its peers
// stay silent.
class PrimedRadio : public Radio {
 public:
  explicit PrimedRadio(GossipMessage first) : first_(std::move(first)) {}
  void send(GossipMessage m, uint64_t) override {
    last_ = std::move(m);  // kept, as a real radio keeps it
    ++sent_;
  }
  void receive(uint32_t, uint64_t, std::vector<GossipMessage>& out) override {
    if (!delivered_) out.push_back(first_);
    delivered_ = true;
  }
  uint64_t sent() const { return sent_; }

 private:
  GossipMessage first_, last_;
  bool delivered_ = false;
  uint64_t sent_ = 0;
};

void BM_RobotTick(benchmark::State& state) {
  RobotDef def;
  def.newscast.max_item_age = 0;  // keep the primed cache full for the whole run
  if (state.range(0) > 0) {
    def.evolution.self_adaptive_tau = false;
    def.evolution.fixed_tau = static_cast<uint32_t>(state.range(0));
  }
  PrimedRadio radio(request(1, 0, 2, 19, 1000));
  Robot robot(0, def, 7, &radio, {1});
  std::optional<EvaluationReport> report;
  Rng rng(2, 2);
  std::vector<Sensors> in(256);
  for (auto& s : in) s = sensors(rng);
  uint64_t now = 1000;
  robot.step(now++, in[0], 0, report);
  if (robot.cache_fill() != 20) state.SkipWithError("cache not full");
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(robot.step(now++, in[k & 255], static_cast<int>((k & 63) == 0), report));
    ++k;
  }
  state.counters["evals"] = static_cast<double>(robot.completed_evaluations());
  state.counters["sent"] = static_cast<double>(radio.sent());
}
BENCHMARK(BM_RobotTick)->Arg(0)->Arg(64)->ArgName("fixed_tau");

// Everything: 20 robots gossiping over InMemoryRadio, caches full after the
// warm-up. Reported per robot tick.
void BM_SwarmRobotTick(benchmark::State& state) {
  constexpr uint32_t kRobots = 20;
  RobotDef def;
  def.newscast.max_robot_id = kRobots - 1;
  def.newscast.cache_size = kRobots - 1;  // full once everyone is known
  InMemoryRadio radio;
  std::vector<std::unique_ptr<Robot>> robots;
  for (uint32_t i = 0; i < kRobots; ++i) {
    robots.push_back(std::make_unique<Robot>(i, def, 7, &radio, std::vector<uint32_t>{0}));
  }
  Rng rng(3, 3);
  std::vector<Sensors> in(256);
  for (auto& s : in) s = sensors(rng);
  std::optional<EvaluationReport> report;
  uint64_t now = 0;
  size_t k = 0;
  auto tick = [&] {
    for (auto& r : robots) {
      benchmark::DoNotOptimize(r->step(now, in[k & 255], static_cast<int>((k & 63) == 0), report));
      ++k;
    }
    ++now;
  };
  for (int t = 0; t < 3000; ++t) tick();
  for (auto _ : state) tick();
  state.SetItemsProcessed(state.iterations() * kRobots);
  double fill = 0;
  for (auto& r : robots) fill += static_cast<double>(r->cache_fill()) / kRobots;
  state.counters["cache_fill"] = fill;
  state.counters["ns_per_robot_tick"] = benchmark::Counter(
      static_cast<double>(state.iterations() * kRobots), benchmark::Counter::kIsRate |
                                                             benchmark::Counter::kInvert);
}
BENCHMARK(BM_SwarmRobotTick);

// One request into a full cache (c = 20, mu = 3): envelope checks, the reply
// (a copy of the cache plus a fresh item), validation of the fresher items and
// the merge. The request's 20 items are all fresher than the cache's, so every
// one is validated and merged and the cache's 20 are pushed out.
void BM_NewscastMerge(benchmark::State& state) {
  NewscastDef def;
  Newscast base(0, def, GeneSpace{}, 1, {});
  const auto own = population(0, 2);
  std::vector<GossipMessage> out;
  base.on_message(request(1, 0, 2, 19, 1000), 1000, own, out);  // 20 items about 1..20
  if (base.cache_fill() != 20) state.SkipWithError("cache not full");
  const GossipMessage msg = request(21, 0, 22, 20, 2000);  // 21 fresher items
  for (auto _ : state) {
    state.PauseTiming();
    Newscast n = base;
    GossipMessage m = msg;
    out.clear();
    state.ResumeTiming();
    n.on_message(std::move(m), 2000, own, out);
    benchmark::DoNotOptimize(n.cache_fill());
  }
}
BENCHMARK(BM_NewscastMerge);

// The same with the cache already holding the request's items: the common
// case in a converged overlay, where most items are not fresher.
void BM_NewscastMergeNothingNew(benchmark::State& state) {
  NewscastDef def;
  Newscast n(0, def, GeneSpace{}, 1, {});
  const auto own = population(0, 2);
  std::vector<GossipMessage> out;
  const GossipMessage msg = request(21, 0, 22, 19, 2000);
  n.on_message(GossipMessage(msg), 2000, own, out);
  for (auto _ : state) {
    state.PauseTiming();
    GossipMessage m = msg;
    out.clear();
    state.ResumeTiming();
    n.on_message(std::move(m), 2000, own, out);
  }
}
BENCHMARK(BM_NewscastMergeNothingNew);

// Baseline: copying one full message (21 items), what a radio's send costs.
void BM_CopyFullMessage(benchmark::State& state) {
  const GossipMessage msg = request(21, 0, 22, 20, 2000);
  for (auto _ : state) {
    GossipMessage m = msg;
    benchmark::DoNotOptimize(m.items.data());
  }
}
BENCHMARK(BM_CopyFullMessage);

}  // namespace
}  // namespace swarm::robot
