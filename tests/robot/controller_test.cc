#include "robot_node/controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/rng.h"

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

}  // namespace
}  // namespace swarm::robot
