#include "robot_node/robot_def.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace swarm::robot {
namespace {

using ::testing::HasSubstr;

TEST(RobotDefTest, DefaultsAreThoseOfTheDesign) {
  const RobotDef d;
  EXPECT_EQ(d.evolution.mu, 3u);
  EXPECT_EQ(d.evolution.rho, 0.5);
  EXPECT_TRUE(d.evolution.self_adaptive_tau);
  EXPECT_EQ(d.evolution.fixed_tau, 256u);
  EXPECT_EQ(d.evolution.tau_min, 50u);
  EXPECT_EQ(d.evolution.tau_max, 3000u);
  EXPECT_EQ(d.evolution.sigma_floor, 0.001);
  EXPECT_EQ(d.evolution.x_tau_step, 0.1);
  EXPECT_EQ(d.evolution.bounds, GeneBounds::kBounded);
  EXPECT_EQ(d.evolution.sigma_max, 1.0);
  EXPECT_EQ(d.evolution.weight_max, 10.0);
  EXPECT_EQ(d.body.max_speed, 2.0);
  EXPECT_EQ(d.newscast.cache_size, 20u);
  EXPECT_EQ(d.newscast.period, 100u);
  EXPECT_EQ(kWeightCount, 42);
  EXPECT_EQ(kGeneCount, 85);
  EXPECT_TRUE(validate(d).ok());
}

TEST(RobotDefTest, ValidateNamesTheProblem) {
  struct Case {
    void (*edit)(RobotDef&);
    const char* reason;
  };
  const Case cases[] = {
      {[](RobotDef& d) { d.evolution.mu = 0; }, "mu must be >= 1"},
      {[](RobotDef& d) { d.evolution.rho = 1.5; }, "rho must be in [0,1]"},
      {[](RobotDef& d) { d.evolution.tau_min = 4000; }, "tau_min must be <= tau_max"},
      {[](RobotDef& d) { d.evolution.tau_min = 0; }, "tau_min must be >= 1"},
      {[](RobotDef& d) { d.evolution.fixed_tau = 0; }, "fixed_tau must be >= 1"},
      {[](RobotDef& d) { d.evolution.sigma_floor = 0; }, "sigma_floor must be finite and > 0"},
      {[](RobotDef& d) { d.evolution.x_tau_step = -1; }, "x_tau_step"},
      {[](RobotDef& d) { d.evolution.sigma_max = 0.0001; }, "sigma_max must be in [sigma_floor, 1e30]"},
      {[](RobotDef& d) { d.evolution.weight_max = 0.5; }, "weight_max must be in [1, 1e30]"},
      {[](RobotDef& d) { d.evolution.sigma_floor = 1e200; }, "sigma_floor must be < 1e30"},
      {[](RobotDef& d) { d.body.max_speed = 0; }, "max_speed"},
      {[](RobotDef& d) { d.newscast.cache_size = 0; }, "cache_size must be >= 1"},
      {[](RobotDef& d) { d.newscast.period = 0; }, "period must be >= 1"},
      {[](RobotDef& d) { d.newscast.reply_timeout = 0; }, "reply_timeout"},
      {[](RobotDef& d) { d.newscast.max_robot_id = 1u << 24; }, "max_robot_id"},
      {[](RobotDef& d) { d.newscast.max_message_items = 20; }, "max_message_items"},
      {[](RobotDef& d) { d.newscast.max_population = 2; }, "max_population must be >= evolution.mu"},
      {[](RobotDef& d) { d.newscast.max_item_age = 10; }, "max_item_age"},
      {[](RobotDef& d) { d.newscast.seed_contact = 1.5; }, "seed_contact must be in [0, 1]"},
      {[](RobotDef& d) { d.newscast.seed_contact = std::nan(""); }, "seed_contact"},
  };
  for (const Case& c : cases) {
    RobotDef d;
    c.edit(d);
    EXPECT_THAT(to_string(validate(d)), HasSubstr(c.reason));
  }
}

TEST(RobotDefTest, GeneSpaceFollowsTheBounds) {
  EvolutionDef d;
  GeneSpace s = gene_space(d);
  EXPECT_EQ(s.weight_max, 10.0);
  EXPECT_EQ(s.sigma_min, 0.001);
  EXPECT_EQ(s.sigma_max, 1.0);
  d.bounds = GeneBounds::kFloorOnly;
  d.sigma_max = 3.0;  // ignored without bounds
  s = gene_space(d);
  EXPECT_EQ(s.weight_max, kGeneNumericLimit);
  EXPECT_EQ(s.sigma_min, 0.001);
  EXPECT_EQ(s.sigma_max, kGeneNumericLimit);
  EXPECT_TRUE(validate(d).ok());
}

}  // namespace
}  // namespace swarm::robot
