// The guarantee of docs/robustness.md on loss: at 50% independent loss on
// the radio the overlay stays connected and the swarm's fitness over a
// fixed budget stays within 10% of the lossless swarm's, while without
// gossip it is far below both. The runs are the robustness grid's own
// (launch/scenarios/robustness/, adaptive tau, season 1, 50 robots), so the
// figures the test asserts are those docs/robustness.md reports.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "experiment/experiment.h"
#include "launch/one_process.h"

namespace swarm::launch {
namespace {

constexpr uint64_t kTicks = 600'000;
constexpr int kSeeds = 5;

struct Outcome {
  double plateau = 0.0;    // the run's plateau F_W
  double connected = 0.0;  // share of samples from tick 100,000 on with one component
};

Outcome run_scenario(const std::string& name, int seed) {
  experiment::Overrides o;
  o.tau = "adaptive";
  o.seed = std::to_string(seed);
  o.ticks = std::to_string(kTicks);
  o.evaluations = "none";
  experiment::Setup s;
  const auto errors =
      experiment::load_setup(std::string(SWARM_SCENARIOS) + "/robustness/" + name + ".txtpb", o, &s);
  EXPECT_TRUE(errors.empty()) << experiment::to_string(errors);
  OneProcessSwarm swarm(s, nullptr);
  for (uint64_t t = 0; t < s.ticks; ++t) swarm.step();
  swarm.finish();
  Outcome out;
  out.plateau = swarm.monitor().metrics().overall(s.ticks).plateau;
  int n = 0, one = 0;
  for (const auto& sample : swarm.monitor().metrics().samples()) {
    if (sample.tick < 100'000) continue;
    ++n;
    one += sample.overlay_components == 1;
  }
  out.connected = n ? static_cast<double>(one) / n : 0.0;
  return out;
}

// Measured (2026-12-22, seeds 1-5, 600k ticks): plateau F_W lossless
// 0.234, at 50% loss 0.226 (0.968 of it; seed by seed 0.87-1.08), without
// gossip 0.115; at 50% loss the overlay was one component in 98-100% of the
// samples of each seed. Seeds 1-8 (swarm_sweep) gave 0.992. The test holds the design's claim (within 10%), the
// overlay to 90% of the samples, and gossip's gain to at least 1.5x.
TEST(LossBoundTest, HalfTheGossipLostKeepsTheOverlayAndNinetyPercentOfTheFitness) {
#if defined(__SANITIZE_ADDRESS__)
  // 9M swarm ticks: about 100 s in the Release build, 472 s under the
  // sanitizers, for code paths that the one-process tests there cover in
  // less than a second each; the Release suite holds this guarantee.
  GTEST_SKIP() << "a fitness bound over 9M ticks: held by the Release build's suite";
#endif
  double lossless = 0.0, lossy = 0.0, off = 0.0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Outcome a = run_scenario("season1-loss00", seed);
    const Outcome b = run_scenario("season1-loss50", seed);
    const Outcome c = run_scenario("season1-gossip-off", seed);
    std::printf("seed %d: plateau lossless %.4f, 50%% loss %.4f, no gossip %.4f; connected %.2f / %.2f\n",
                seed, a.plateau, b.plateau, c.plateau, a.connected, b.connected);
    EXPECT_GE(a.connected, 0.95) << "seed " << seed;
    EXPECT_GE(b.connected, 0.90) << "seed " << seed;
    lossless += a.plateau;
    lossy += b.plateau;
    off += c.plateau;
  }
  EXPECT_GE(lossy, 0.9 * lossless);
  EXPECT_GE(lossy, 1.5 * off);
}

}  // namespace
}  // namespace swarm::launch
