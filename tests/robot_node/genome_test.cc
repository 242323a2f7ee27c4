#include "robot_node/genome.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace swarm::robot {
namespace {

TEST(TauTest, EndsOfTheGeneMapToTauMinAndTauMax) {
  const EvolutionDef def;
  EXPECT_EQ(tau_of(def, 0.0), 50u);
  EXPECT_EQ(tau_of(def, 1.0), 3000u);
  EXPECT_EQ(tau_of(def, -3.0), 50u);
  EXPECT_EQ(tau_of(def, 7.0), 3000u);
  EXPECT_EQ(tau_of(def, std::nan("")), 50u);
  // Geometric midpoint: exp((ln 50 + ln 3000) / 2) = 387.3.
  EXPECT_EQ(tau_of(def, 0.5), 387u);
}

TEST(TauTest, EachOctaveIsDrawnEquallyOftenFromAUniformGene) {
  // paper §3.4: p(tau) = 1/(alpha tau), so P(tau in [t, 2t)) = ln 2 / alpha.
  const EvolutionDef def;
  const double alpha = std::log(3000.0) - std::log(50.0);
  Rng rng(5, 0);
  const int n = 400000;
  std::vector<int> octave(6, 0);
  uint64_t below = 0, above = 0;
  for (int i = 0; i < n; ++i) {
    const uint32_t tau = tau_of(def, rng.uniform());
    below += tau < def.tau_min;
    above += tau > def.tau_max;
    int k = 0;
    for (uint32_t t = 100; tau >= t && k < 5; t *= 2) ++k;  // [50,100) [100,200) ... [1600,3000]
    ++octave[k];
  }
  EXPECT_EQ(below + above, 0u);
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(octave[k] / static_cast<double>(n), std::log(2.0) / alpha, 0.004) << "octave " << k;
  }
  EXPECT_NEAR(octave[5] / static_cast<double>(n), std::log(3000.0 / 1600.0) / alpha, 0.004);
}

TEST(TauTest, DensityIsOneOverAlphaTau) {
  const EvolutionDef def;
  const double alpha = std::log(3000.0) - std::log(50.0);
  Rng rng(6, 0);
  const int n = 400000;
  int near_100 = 0, near_1000 = 0;  // bins [95,105) and [950,1050)
  for (int i = 0; i < n; ++i) {
    const uint32_t tau = tau_of(def, rng.uniform());
    near_100 += tau >= 95 && tau < 105;
    near_1000 += tau >= 950 && tau < 1050;
  }
  // integral of 1/(alpha t) over [0.95x, 1.05x) = ln(1.05/0.95)/alpha, whatever x.
  const double expect = std::log(1.05 / 0.95) / alpha;
  EXPECT_NEAR(near_100 / static_cast<double>(n), expect, 0.0025);
  EXPECT_NEAR(near_1000 / static_cast<double>(n), expect, 0.0025);
}

TEST(TauTest, FixedModeIgnoresTheGene) {
  EvolutionDef def;
  def.self_adaptive_tau = false;
  for (uint32_t t : {64u, 128u, 256u, 512u, 1024u, 2048u}) {
    def.fixed_tau = t;
    for (double x : {0.0, 0.3, 1.0, -2.0}) EXPECT_EQ(tau_of(def, x), t);
  }
}

TEST(GenomeTest, InitialGenesAreUniformWithTheSigmaFloor) {
  EvolutionDef def;
  def.sigma_floor = 0.2;  // large, so the floor visibly applies
  Rng rng(1, 2);
  double sum = 0;
  int at_floor = 0, n = 0;
  for (int k = 0; k < 500; ++k) {
    const auto g = random_genes(def, rng);
    ASSERT_EQ(g.size(), static_cast<size_t>(kGeneCount));
    for (int i = 0; i < kGeneCount; ++i) {
      ASSERT_GE(g[i], 0.0);
      ASSERT_LT(g[i], 1.0);
      if (i >= kSigmaFirst && i < kTauGene) {
        ASSERT_GE(g[i], 0.2);
        at_floor += g[i] == 0.2;
      } else {
        sum += g[i];
        ++n;
      }
    }
  }
  EXPECT_NEAR(sum / n, 0.5, 0.01);
  EXPECT_NEAR(at_floor / (500.0 * kWeightCount), 0.2, 0.02);
}

TEST(CrossoverTest, AveragesEveryGene) {
  std::vector<double> a(kGeneCount), b(kGeneCount), c;
  for (int i = 0; i < kGeneCount; ++i) {
    a[i] = i;
    b[i] = 3.0 * i + 1.0;
  }
  average_crossover(a, b, c);
  ASSERT_EQ(c.size(), a.size());
  for (int i = 0; i < kGeneCount; ++i) EXPECT_DOUBLE_EQ(c[i], 2.0 * i + 0.5);
}

TEST(MutationTest, LearningRatesAreSchwefels) {
  EXPECT_DOUBLE_EQ(eta0(), 1.0 / std::sqrt(84.0));
  EXPECT_DOUBLE_EQ(eta(), 1.0 / std::sqrt(2.0 * std::sqrt(42.0)));
}

TEST(MutationTest, StepSizesNeverGoBelowTheFloor) {
  const EvolutionDef def;
  Rng rng(3, 0);
  std::vector<double> g(kGeneCount, 0.5);
  for (int i = kSigmaFirst; i < kTauGene; ++i) g[i] = def.sigma_floor;
  for (int k = 0; k < 2000; ++k) {
    mutate(def, rng, g);
    for (int i = kSigmaFirst; i < kTauGene; ++i) ASSERT_GE(g[i], def.sigma_floor);
  }
}

TEST(MutationTest, MeanLogStepSizeChangeIsZero) {
  const EvolutionDef def;
  Rng rng(4, 0);
  double sum = 0, sum_sq = 0;
  int n = 0;
  for (int k = 0; k < 5000; ++k) {
    std::vector<double> g(kGeneCount, 0.5);  // sigma 0.5: far above the floor
    mutate(def, rng, g);
    for (int i = kSigmaFirst; i < kTauGene; ++i) {
      const double d = std::log(g[i] / 0.5);
      sum += d;
      sum_sq += d * d;
      ++n;
    }
  }
  const double mean = sum / n;
  const double var = sum_sq / n - mean * mean;
  // The shared N(0,1) per genome makes draws within a genome correlated: the
  // mean's sd is ~ eta0 / sqrt(5000) = 0.0015.
  EXPECT_NEAR(mean, 0.0, 0.006);
  EXPECT_NEAR(var, eta0() * eta0() + eta() * eta(), 0.01);
}

TEST(MutationTest, WeightsMoveByTheirNewStepSize) {
  const EvolutionDef def;
  Rng rng(8, 0);
  double sum_sq = 0;
  int n = 0;
  for (int k = 0; k < 5000; ++k) {
    std::vector<double> g(kGeneCount, 0.0);
    for (int i = kSigmaFirst; i < kTauGene; ++i) g[i] = 0.01;
    mutate(def, rng, g);
    for (int i = 0; i < kWeightCount; ++i) {
      const double z = g[i] / g[kSigmaFirst + i];  // ~ N(0,1)
      sum_sq += z * z;
      ++n;
    }
  }
  EXPECT_NEAR(sum_sq / n, 1.0, 0.02);
}

TEST(MutationTest, XTauTakesGaussianStepsAndStaysInTheUnitInterval) {
  const EvolutionDef def;
  Rng rng(9, 0);
  double sum = 0, sum_sq = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    std::vector<double> g(kGeneCount, 0.5);
    mutate(def, rng, g);
    sum += g[kTauGene] - 0.5;
    sum_sq += (g[kTauGene] - 0.5) * (g[kTauGene] - 0.5);
  }
  EXPECT_NEAR(sum / n, 0.0, 0.003);
  EXPECT_NEAR(std::sqrt(sum_sq / n), def.x_tau_step, 0.003);
  std::vector<double> g(kGeneCount, 0.5);
  g[kTauGene] = 0.99;
  for (int k = 0; k < 5000; ++k) {
    mutate(def, rng, g);
    ASSERT_GE(g[kTauGene], 0.0);
    ASSERT_LE(g[kTauGene], 1.0);
  }
}

TEST(MutationTest, ReflectionFoldsIntoTheUnitInterval) {
  EXPECT_DOUBLE_EQ(reflect_unit(0.3), 0.3);
  EXPECT_DOUBLE_EQ(reflect_unit(1.25), 0.75);
  EXPECT_DOUBLE_EQ(reflect_unit(-0.25), 0.25);
  EXPECT_DOUBLE_EQ(reflect_unit(2.5), 0.5);
  EXPECT_DOUBLE_EQ(reflect_unit(1.0), 1.0);
}

}  // namespace
}  // namespace swarm::robot

namespace swarm::robot {
namespace {

EvolutionDef def_with(GeneBounds b) {
  EvolutionDef def;
  def.bounds = b;
  return def;
}

class GeneSpaceTest : public ::testing::TestWithParam<GeneBounds> {};

// docs/design.md, "Wire checks": an honest genome is never rejected. 10^6 generations along
// one lineage (each child the previous one, crossed with itself: crossover of
// equal parents is the identity) never leave the gene space that receivers
// check, in either mode.
TEST_P(GeneSpaceTest, AMillionMutationsAlongOneLineageStayInTheGeneSpace) {
  const EvolutionDef def = def_with(GetParam());
  const GeneSpace space = gene_space(def);
  Rng rng(11, 3);
  std::vector<double> g = random_genes(def, rng);
  double max_weight = 0.0, max_sigma = 0.0;
  for (int k = 0; k < 1'000'000; ++k) {
    mutate(def, rng, g);
    const GeneCheck c = check_genes(space, 1.0, g, 0.5);
    ASSERT_EQ(c, GeneCheck::kGenesOk) << "generation " << k << ": " << to_string(c);
    for (int i = 0; i < kWeightCount; ++i) max_weight = std::max(max_weight, std::fabs(g[i]));
    for (int i = kSigmaFirst; i < kTauGene; ++i) max_sigma = std::max(max_sigma, g[i]);
  }
  if (GetParam() == GeneBounds::kBounded) {
    // The lineage explores its whole box, reaching near its walls.
    EXPECT_GT(max_weight, 0.9 * def.weight_max);
    EXPECT_LE(max_weight, def.weight_max);
    EXPECT_EQ(max_sigma, def.sigma_max);
  } else {
    // Unbounded: log(sigma) random-walks (sd ~0.3 a generation) far out.
    EXPECT_GT(max_sigma, 1e6);
  }
}

// Children of parents at every corner of the gene space (weights at +-limit,
// step sizes at the floor and the ceiling, x_tau at 0 and 1) stay inside it.
TEST_P(GeneSpaceTest, ChildrenOfExtremeParentsStayInTheGeneSpace) {
  const EvolutionDef def = def_with(GetParam());
  const GeneSpace space = gene_space(def);
  Rng rng(12, 4);
  auto corner = [&] {
    std::vector<double> g(kGeneCount);
    for (int i = 0; i < kWeightCount; ++i) g[i] = rng.bernoulli(0.5) ? space.weight_max : -space.weight_max;
    for (int i = kSigmaFirst; i < kTauGene; ++i) g[i] = rng.bernoulli(0.5) ? space.sigma_max : space.sigma_min;
    g[kTauGene] = rng.bernoulli(0.5) ? 1.0 : 0.0;
    return g;
  };
  std::vector<double> child;
  for (int k = 0; k < 20000; ++k) {
    const std::vector<double> a = corner(), b = corner();
    ASSERT_EQ(check_genes(space, 1.0, a, 1.0), GeneCheck::kGenesOk);
    average_crossover(a, b, child);
    ASSERT_EQ(check_genes(space, 1.0, child, 0.0), GeneCheck::kGenesOk) << "crossover " << k;
    mutate(def, rng, child);
    ASSERT_EQ(check_genes(space, 1.0, child, 0.0), GeneCheck::kGenesOk) << "mutation " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, GeneSpaceTest,
                         ::testing::Values(GeneBounds::kFloorOnly, GeneBounds::kBounded),
                         [](const auto& info) { return std::string(to_string(info.param)); });

// Floor-only is the paper's arithmetic: sigma' = max(floor, sigma e^...),
// x' = x + sigma' N, nothing else (the numeric limit binds only past 1e150).
TEST(GeneSpaceTest, FloorOnlyIsThePapersArithmetic) {
  const EvolutionDef def = def_with(GeneBounds::kFloorOnly);
  Rng init(13, 0);
  std::vector<double> g = random_genes(def, init);
  g[0] = 5e6;  // far past any bound of the bounded mode
  std::vector<double> want = g;
  Rng a(14, 1), b(14, 1);
  mutate(def, a, g);
  const double common = eta0() * b.normal();
  for (int i = 0; i < kWeightCount; ++i) {
    double& s = want[kSigmaFirst + i];
    s = std::max(def.sigma_floor, s * std::exp(common + eta() * b.normal()));
    want[i] += s * b.normal();
  }
  want[kTauGene] = reflect_unit(want[kTauGene] + def.x_tau_step * b.normal());
  EXPECT_EQ(g, want);
}

TEST(GeneSpaceTest, BoundedReflectsWeightsAndClampsStepSizes) {
  EvolutionDef def = def_with(GeneBounds::kBounded);
  def.sigma_max = 50.0;  // steps far larger than the weight box
  Rng rng(15, 2);
  std::vector<double> g = random_genes(def, rng);
  for (int i = kSigmaFirst; i < kTauGene; ++i) g[i] = 50.0;
  int at_sigma_max = 0;
  for (int k = 0; k < 1000; ++k) {
    mutate(def, rng, g);
    for (int i = 0; i < kWeightCount; ++i) ASSERT_LE(std::fabs(g[i]), def.weight_max);
    for (int i = kSigmaFirst; i < kTauGene; ++i) at_sigma_max += g[i] == def.sigma_max;
  }
  EXPECT_GT(at_sigma_max, 0);  // clamped, so the ceiling itself is taken
  EXPECT_DOUBLE_EQ(reflect_symmetric(12.0, 10.0), 8.0);
  EXPECT_DOUBLE_EQ(reflect_symmetric(-13.0, 10.0), -7.0);
  EXPECT_DOUBLE_EQ(reflect_symmetric(31.0, 10.0), -9.0);
  EXPECT_EQ(reflect_symmetric(-4.25, 10.0), -4.25);  // inside: exact
}

TEST(GeneSpaceTest, CheckNamesWhatIsWrong) {
  const GeneSpace space = gene_space(EvolutionDef{});
  Rng rng(16, 0);
  const std::vector<double> ok = random_genes(EvolutionDef{}, rng);
  EXPECT_EQ(check_genes(space, 100.0, ok, 3.0), GeneCheck::kGenesOk);
  EXPECT_EQ(check_genes(space, 100.0, ok, 100.5), GeneCheck::kOutOfRange);
  EXPECT_EQ(check_genes(space, 100.0, ok, -0.1), GeneCheck::kOutOfRange);
  EXPECT_EQ(check_genes(space, 100.0, std::vector<double>(3, 0.5), 1.0), GeneCheck::kWrongGeneCount);
  std::vector<double> g = ok;
  g[7] = 10.01;
  EXPECT_EQ(check_genes(space, 100.0, g, 1.0), GeneCheck::kOutOfRange);
  g[7] = std::nan("");
  EXPECT_EQ(check_genes(space, 100.0, g, 1.0), GeneCheck::kNonFinite);
}

}  // namespace
}  // namespace swarm::robot
