// The robot's evolutionary loop (docs/design.md, "Evolution") without a world: fake sensors,
// a toy plant model, no radio.

#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <vector>

#include "robot_node/controller.h"
#include "robot_node/genome.h"
#include "robot_node/robot.h"
#include "test_util.h"

namespace swarm::robot {
namespace {

RobotDef fixed_tau_def(uint32_t tau) {
  RobotDef def;
  def.evolution.self_adaptive_tau = false;
  def.evolution.fixed_tau = tau;
  return def;
}

TEST(RobotTest, AnEvaluationOfTauTicksSpansTauCalls) {
  Robot robot(4, fixed_tau_def(64), 1, nullptr, {});
  std::optional<EvaluationReport> report;
  std::vector<uint64_t> ends;
  for (uint64_t t = 0; t < 64 * 5 + 1; ++t) {
    robot.step(t, Sensors{}, 0, report);
    if (report) ends.push_back(t);
  }
  // Call 0 starts the first evaluation (credits nothing); calls 1..64 credit its
  // 64 world steps, and so on.
  EXPECT_EQ(ends, (std::vector<uint64_t>{64, 128, 192, 256, 320}));
}

TEST(RobotTest, EachWorldStepIsCreditedToTheGenomeThatDroveIt) {
  Robot robot(0, fixed_tau_def(50), 1, nullptr, {});
  std::optional<EvaluationReport> report;
  std::vector<EvaluationReport> reports;
  // Plants on the first call precede any motor of ours: not credited.
  robot.step(0, Sensors{}, 7, report);
  for (uint64_t t = 1; t <= 50 * 6; ++t) {
    robot.step(t, Sensors{}, 1, report);  // one plant per world step
    if (report) reports.push_back(*report);
  }
  ASSERT_EQ(reports.size(), 6u);
  for (const auto& r : reports) {
    EXPECT_EQ(r.plants, 50u);
    EXPECT_DOUBLE_EQ(r.fitness, 100.0);  // 100 * plants / tau
  }
}

TEST(RobotTest, InitialGenomesAreEvaluatedFirstInTurn) {
  Robot robot(3, fixed_tau_def(50), 9, nullptr, {});
  const auto initial = robot.population();
  ASSERT_EQ(initial.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(initial[i].id, (uint64_t{3} << 40) | (i + 1));
    EXPECT_EQ(initial[i].parent_a, 0u);
    EXPECT_EQ(initial[i].evaluations, 0u);
  }
  std::optional<EvaluationReport> report;
  std::vector<EvaluationReport> reports;
  for (uint64_t t = 0; reports.size() < 3; ++t) {
    robot.step(t, Sensors{}, static_cast<int>(t % 3 == 0), report);
    if (report) reports.push_back(*report);
  }
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_FALSE(reports[i].is_child);
    EXPECT_EQ(reports[i].genome_id, initial[i].id);
    EXPECT_EQ(reports[i].genome_evaluations, 1u);
    EXPECT_EQ(reports[i].genome_fitness, reports[i].fitness);
  }
}

// Runs a robot on the toy task and returns every report.
std::vector<EvaluationReport> run_toy(Robot& robot, uint64_t ticks, uint64_t task_seed,
                                      std::vector<std::vector<GenomeRecord>>* pops = nullptr) {
  testing::ToyTask task(task_seed);
  std::optional<EvaluationReport> report;
  std::vector<EvaluationReport> reports;
  int plants = 0;
  for (uint64_t t = 0; t < ticks; ++t) {
    const Motor m = robot.step(t, task.sense(), plants, report);
    plants = task.eat(m);
    if (report) {
      reports.push_back(*report);
      if (pops) pops->push_back(robot.population());
    }
  }
  return reports;
}

TEST(RobotTest, ReevaluatedFitnessIsTheMeanOfAllItsEvaluations) {
  Robot robot(1, fixed_tau_def(50), 2, nullptr, {});
  const auto reports = run_toy(robot, 50 * 400, 3);
  std::map<uint64_t, std::vector<double>> evals;
  int reevaluations = 0;
  for (const auto& r : reports) {
    auto& e = evals[r.genome_id];
    e.push_back(r.fitness);
    double mean = 0;
    for (double f : e) mean += f;
    mean /= e.size();
    EXPECT_NEAR(r.genome_fitness, mean, 1e-9);
    EXPECT_EQ(r.genome_evaluations, e.size());
    reevaluations += e.size() > 1;
  }
  EXPECT_GT(reevaluations, 100);
}

TEST(RobotTest, AChildReplacesTheWorstLocalGenomeOnlyIfBetter) {
  Robot robot(2, fixed_tau_def(50), 5, nullptr, {});
  std::vector<std::vector<GenomeRecord>> pops;
  const auto reports = run_toy(robot, 50 * 400, 4, &pops);
  int accepted = 0, refused = 0;
  for (size_t k = 3; k < reports.size(); ++k) {
    const auto& r = reports[k];
    if (!r.is_child) continue;
    const auto& before = pops[k - 1];
    const auto& after = pops[k];
    size_t worst = 0;
    for (size_t i = 1; i < before.size(); ++i) {
      if (before[i].fitness < before[worst].fitness) worst = i;
    }
    const bool better = r.fitness > before[worst].fitness;
    for (size_t i = 0; i < before.size(); ++i) {
      if (better && i == worst) {
        EXPECT_EQ(after[i].id, r.genome_id);
        EXPECT_EQ(after[i].evaluations, 1u);
      } else {
        EXPECT_EQ(after[i], before[i]);
      }
    }
    (better ? accepted : refused)++;
  }
  EXPECT_GT(accepted, 10);
  EXPECT_GT(refused, 10);
}

TEST(RobotTest, ReevaluationsAndChildrenComeInTheRatioRho) {
  Robot robot(2, fixed_tau_def(50), 6, nullptr, {});
  const auto reports = run_toy(robot, 50 * 2003, 5);
  int children = 0;
  for (size_t k = 3; k < reports.size(); ++k) children += reports[k].is_child;
  EXPECT_NEAR(children / static_cast<double>(reports.size() - 3), 0.5, 0.04);
  EXPECT_EQ(robot.children_made(), static_cast<uint64_t>(children) + robot.evaluating_child());
}

TEST(RobotTest, GenomeIdsAreUniqueAndNameTheirRobot) {
  Robot robot(77, fixed_tau_def(50), 6, nullptr, {});
  const auto reports = run_toy(robot, 50 * 300, 6);
  std::set<uint64_t> child_ids;
  for (const auto& r : reports) {
    EXPECT_EQ(r.genome_id >> 40, 77u);
    if (r.is_child) {
      EXPECT_TRUE(child_ids.insert(r.genome_id).second);
      EXPECT_NE(r.parent_a, 0u);
      EXPECT_NE(r.parent_b, 0u);
    }
  }
}

TEST(RobotTest, SelfAdaptiveTauFollowsTheGenomesGene) {
  RobotDef def;  // self-adaptive, 50..3000
  Robot robot(0, def, 11, nullptr, {});
  testing::ToyTask task(1);
  std::optional<EvaluationReport> report;
  std::set<uint32_t> taus;
  for (uint64_t t = 0; t < 100000; ++t) {
    if (robot.evaluation_ticks() == 0) {
      EXPECT_EQ(robot.tau(), tau_of(def.evolution, robot.current_genome().genes[kTauGene]));
      taus.insert(robot.tau());
    }
    robot.step(t, task.sense(), 0, report);
    if (report) {
      EXPECT_GE(report->tau, 50u);
      EXPECT_LE(report->tau, 3000u);
    }
  }
  EXPECT_GT(taus.size(), 20u);
}

TEST(RobotTest, ConstructorRefusesAnInvalidDef) {
  RobotDef def;
  def.evolution.mu = 0;
  EXPECT_THROW(Robot(0, def, 1, nullptr, {}), std::invalid_argument);
  EXPECT_THROW(Robot(5000, RobotDef{}, 1, nullptr, {}), std::invalid_argument);
}

// The true worth of a genome on the toy task: its mean fitness over a long run
// without evolution (20,000 ticks: sd ~ 0.35 fitness points).
double true_fitness(const std::vector<double>& genes) {
  Controller c(2.0);
  c.set_weights(genes);
  testing::ToyTask task(999);
  int plants = 0;
  for (int t = 0; t < 20000; ++t) plants += task.eat(c.act(task.sense()));
  return 100.0 * plants / 20000.0;
}

TEST(EvolutionTest, ASingleRobotsBestFitnessClimbsOnAToyTask) {
  for (uint64_t seed : {21, 22, 23}) {
    Robot robot(0, fixed_tau_def(100), seed, nullptr, {});
    double initial_best = 0;
    for (const auto& g : robot.population()) initial_best = std::max(initial_best, true_fitness(g.genes));
    run_toy(robot, 100 * 3000, seed);
    const auto& pop = robot.population();
    size_t best = 0;  // the robot's own pick: highest estimated fitness
    for (size_t i = 1; i < pop.size(); ++i) {
      if (pop[i].fitness > pop[best].fitness) best = i;
    }
    const double final_best = true_fitness(pop[best].genes);
    // Measured (seeds 21-30): initial best 24-58 (mostly ~30), final 67-73;
    // a perfect controller scores ~100 but noise at tau = 100 (sd ~5) and
    // mu = 3 make ~73 where this robot settles.
    EXPECT_GT(final_best, initial_best + 10.0) << "seed " << seed;
    EXPECT_GT(final_best, 60.0) << "seed " << seed;
    // The estimate is honest up to noise and selection luck.
    EXPECT_NEAR(pop[best].fitness, final_best, 12.0) << "seed " << seed;
  }
}

TEST(EvolutionTest, NoisyFitnessDoesNotFreezeThePopulation) {
  // tau = 20: one evaluation is 20 coin flips, so a lucky genome is far above
  // its true worth. Re-evaluation averages that luck away, so children keep
  // getting in throughout the run instead of facing a frozen lucky elite.
  Robot robot(0, fixed_tau_def(20), 31, nullptr, {});
  std::vector<std::vector<GenomeRecord>> pops;
  const auto reports = run_toy(robot, 20 * 8000, 9, &pops);
  // A child got in iff it is in the population right after its evaluation.
  auto accepted_at = [&](size_t k) {
    if (!reports[k].is_child) return false;
    for (const auto& g : pops[k]) {
      if (g.id == reports[k].genome_id) return true;
    }
    return false;
  };
  const size_t quarter = reports.size() / 4;
  for (int q = 0; q < 4; ++q) {
    int accepted = 0;
    for (size_t k = q * quarter; k < (q + 1) * quarter; ++k) accepted += accepted_at(k);
    EXPECT_GT(accepted, 20) << "quarter " << q;
  }
  // Re-evaluated genomes' estimates regress: the mean change of a genome's
  // fitness on re-evaluation is negative (its earlier score was selected luck).
  double drift = 0;
  int n = 0;
  std::map<uint64_t, double> last;
  for (const auto& r : reports) {
    auto it = last.find(r.genome_id);
    if (it != last.end()) {
      drift += r.genome_fitness - it->second;
      ++n;
    }
    last[r.genome_id] = r.genome_fitness;
  }
  EXPECT_LT(drift / n, 0.0);
}

}  // namespace
}  // namespace swarm::robot
