#include "world_server/world_lines.h"

#include <gtest/gtest.h>

namespace swarm::world {
namespace {

TEST(WorldLinesTest, TheProgressLineGivesRateAndTimeLeft) {
  EXPECT_EQ(progress_line(1200, 30000, 2.0, 49, 50), "tick 1200/30000  600 ticks/s  robots present 49/50  ETA 48s");
  // Before the first tick there is no rate and no time left to tell.
  EXPECT_EQ(progress_line(0, 30000, 0.0, 0, 50), "tick 0/30000  0 ticks/s  robots present 0/50  ETA ?");
}

TEST(WorldLinesTest, TheFinalLineCountsWhatTheLockstepMet) {
  RunStats run;
  run.seconds = 50;
  run.republished = 3;
  run.deadlines_missed = 2;
  EXPECT_EQ(final_line(30000, run, 4, 5, "malformed samples 6 (6 motor)", 0),
            "world_server: 30000 ticks in 50s (600 ticks/s), deadlines missed 2, frames republished 3, late motors 5; "
            "dropped: 4 motors rejected, malformed samples 6 (6 motor); exit 0 (done)");
  EXPECT_EQ(final_line(0, RunStats{}, 0, 0, "", 130).substr(0, 33), "world_server: 0 ticks in 0s (0 ti");
}

}  // namespace
}  // namespace swarm::world
