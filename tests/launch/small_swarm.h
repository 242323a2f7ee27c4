#pragma once
// A small one-process swarm for tests: 10 robots (or `robots`), 20,000
// ticks of season 2, samples every 1,000 ticks over a window of 5,000, and
// `extra` experiment text on top.
#include <gtest/gtest.h>

#include <string>

#include "experiment/experiment.h"
#include "launch/one_process.h"

namespace swarm::launch {

inline experiment::Setup small_setup(uint64_t seed, const std::string& extra = "", int robots = 10) {
  experiment::ExperimentFile f;
  const std::string text = "robots: " + std::to_string(robots) + "\nticks: 20000\nseasons: [2]\nseed: " +
                           std::to_string(seed) + "\noutput { sample_step: 1000 window: 5000 }\n" + extra;
  EXPECT_TRUE(f.parse(text, "test").empty());
  experiment::Setup s;
  const auto errors = experiment::make_setup(f, &s);
  EXPECT_TRUE(errors.empty()) << experiment::to_string(errors);
  return s;
}

inline void run(OneProcessSwarm& s, uint64_t ticks) {
  for (uint64_t i = 0; i < ticks; ++i) s.step();
}

}  // namespace swarm::launch
