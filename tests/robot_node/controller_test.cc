#include "robot_node/controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <vector>

#include "core/rng.h"

namespace swarm::robot {
namespace {

// The documented layout, written out in plain doubles.
Motor reference(const std::vector<double>& w, const Sensors& s, double max_speed) {
  double in[kInputs];
  for (int i = 0; i < kSensorCount; ++i) in[i] = s[i];
  in[kSensorCount] = 1.0;
  double h[kHidden];
  for (int j = 0; j < kHidden; ++j) {
    double a = 0;
    for (int i = 0; i < kInputs; ++i) a += w[j * kInputs + i] * in[i];
    h[j] = std::tanh(a);
  }
  double o[kOutputs];
  for (int k = 0; k < kOutputs; ++k) {
    double a = 0;
    for (int j = 0; j < kHidden; ++j) a += w[36 + k * kHidden + j] * h[j];
    o[k] = std::tanh(a);
  }
  auto clamp = [&](double v) { return std::clamp(v, -max_speed, max_speed); };
  return Motor{static_cast<float>(clamp(max_speed * (o[0] + o[1]))),
               static_cast<float>(clamp(max_speed * (o[0] - o[1])))};
}

TEST(ControllerTest, MatchesTheDocumentedWeightLayout) {
  Rng rng(1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> w(kGeneCount);
    for (double& v : w) v = rng.uniform(-2.0, 2.0);
    Sensors s;
    for (float& v : s) v = static_cast<float>(rng.uniform());
    Controller c(2.0);
    c.set_weights(w);
    const Motor got = c.act(s);
    const Motor want = reference(w, s, 2.0);
    EXPECT_NEAR(got.left, want.left, 2e-5);
    EXPECT_NEAR(got.right, want.right, 2e-5);
  }
}

TEST(ControllerTest, BiasDrivesStraightAndSecondOutputTurns) {
  std::vector<double> w(kGeneCount, 0.0);
  w[0 * kInputs + kSensorCount] = 20.0;  // bias -> hidden 0: h0 = 1
  w[36 + 0 * kHidden + 0] = 20.0;        // hidden 0 -> output 1: o1 = 1
  Controller c(2.0);
  c.set_weights(w);
  Sensors s{};
  Motor m = c.act(s);
  EXPECT_FLOAT_EQ(m.left, 2.0f);
  EXPECT_FLOAT_EQ(m.right, 2.0f);
  w[36 + 0 * kHidden + 0] = 0.0;
  w[36 + 1 * kHidden + 0] = 20.0;  // hidden 0 -> output 2: spin
  c.set_weights(w);
  m = c.act(s);
  EXPECT_FLOAT_EQ(m.left, 2.0f);
  EXPECT_FLOAT_EQ(m.right, -2.0f);
}

TEST(ControllerTest, WheelsAreClampedToMaxSpeed) {
  Rng rng(2, 2);
  Controller c(1.5);
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<double> w(kGeneCount);
    for (double& v : w) v = rng.uniform(-50.0, 50.0);
    c.set_weights(w);
    Sensors s;
    for (float& v : s) v = static_cast<float>(rng.uniform());
    const Motor m = c.act(s);
    ASSERT_LE(std::fabs(m.left), 1.5f);
    ASSERT_LE(std::fabs(m.right), 1.5f);
  }
}


// Weights at every scale the gene spaces allow, with exact zeros, and
// sensors at their ends as well as between.
double any_weight(Rng& rng) {
  switch (rng.below(6)) {
    case 0: return 0.0;
    case 1: return rng.uniform(-1e-30, 1e-30);
    case 2: return rng.uniform(-1e6, 1e6);
    case 3: return rng.uniform(-10.0, 10.0);
    default: return rng.uniform(-2.0, 2.0);
  }
}
float any_sensor(Rng& rng) {
  switch (rng.below(4)) {
    case 0: return 0.0f;
    case 1: return 1.0f;
    default: return static_cast<float>(rng.uniform());
  }
}

// The batch must give each robot exactly what its own act() gives: the
// one-process swarm drives every robot through it, a robot_node process
// through act(), and the two transports are held bit-identical.
TEST(ControllerBatchTest, EachMotorIsItsControllersOwnBitForBit) {
  Rng rng(3, 3);
  constexpr int kRobots = 23;  // not a multiple of the batch's 4 lanes
  std::vector<Controller> controllers;
  for (int i = 0; i < kRobots; ++i) controllers.emplace_back(0.5 + 0.25 * i);
  std::vector<Sensors> sensors(kRobots);
  auto reweigh = [&](Controller& c) {
    std::vector<double> w(kGeneCount);
    for (double& v : w) v = any_weight(rng);
    // Now and then silent outputs: their sums are zeros, of either sign
    // (0 * a negative hidden value is -0), which rounding must keep as act() does.
    if (rng.below(4) == 0) std::fill(w.begin() + kHidden * kInputs, w.begin() + kWeightCount, 0.0);
    c.set_weights(w);
  };
  for (Controller& c : controllers) reweigh(c);
  ControllerBatch batch;
  std::vector<int> order(kRobots);
  std::iota(order.begin(), order.end(), 0);
  int compared = 0;
  for (int round = 0; round < 400; ++round) {
    // New weights for some (as evaluations end), some robots left out (as
    // when killed), and every so often another order: lanes change hands.
    for (Controller& c : controllers) {
      if (rng.below(5) == 0) reweigh(c);
    }
    if (round % 10 == 0) {
      for (int i = kRobots - 1; i > 0; --i) std::swap(order[i], order[rng.below(i + 1)]);
    }
    const int n = round % 3 == 0 ? static_cast<int>(rng.below(kRobots + 1)) : kRobots;
    for (Sensors& s : sensors) {
      for (float& v : s) v = any_sensor(rng);
    }
    std::vector<const Controller*> cs;
    std::vector<const Sensors*> ss;
    for (int k = 0; k < n; ++k) {
      cs.push_back(&controllers[order[k]]);
      ss.push_back(&sensors[order[k]]);
    }
    std::vector<Motor> got(n);
    batch.act(cs, ss, got);
    for (int k = 0; k < n; ++k) {
      const Motor want = cs[k]->act(*ss[k]);
      ASSERT_EQ(std::memcmp(&got[k], &want, sizeof want), 0)
          << "round " << round << ", robot " << order[k] << ": " << got[k].left << ", " << got[k].right
          << " against act()'s " << want.left << ", " << want.right;
      ++compared;
    }
  }
  EXPECT_GT(compared, 6000);
}

}  // namespace
}  // namespace swarm::robot
