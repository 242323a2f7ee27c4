#include "monitor/run_folder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace swarm::monitor {
namespace {
namespace fs = std::filesystem;

void spit(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

class RunFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("swarm_run_folder_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RunFolderTest, StateFollowsSummaryAndCheckpoint) {
  const fs::path f = dir_ / "run";
  EXPECT_EQ(inspect_run_folder(f.string()).state, RunFolder::kEmpty);  // missing
  fs::create_directories(f);
  EXPECT_EQ(inspect_run_folder(f.string()).state, RunFolder::kEmpty);
  EXPECT_FALSE(inspect_run_folder(f.string()).has_run_files);
  spit(f / kRunLogFile, "x");
  EXPECT_EQ(inspect_run_folder(f.string()).state, RunFolder::kEmpty);
  EXPECT_FALSE(inspect_run_folder(f.string()).has_run_files);  // the sweep's log only
  spit(f / kTimeseriesFile, "x");
  EXPECT_EQ(inspect_run_folder(f.string()).state, RunFolder::kEmpty);
  EXPECT_TRUE(inspect_run_folder(f.string()).has_run_files);
  spit(f / kCheckpointFile, "x");
  EXPECT_EQ(inspect_run_folder(f.string()).state, RunFolder::kPartial);
  spit(f / kSummaryFile, "{\"complete\": false}");
  EXPECT_EQ(inspect_run_folder(f.string()).state, RunFolder::kPartial);
  spit(f / kSummaryFile, "{ not json");
  EXPECT_EQ(inspect_run_folder(f.string()).state, RunFolder::kPartial);
  spit(f / kSummaryFile, "{\"complete\": true, \"ticks_planned\": \"5000\"}");
  const RunFolderInfo info = inspect_run_folder(f.string());
  EXPECT_EQ(info.state, RunFolder::kComplete);
  EXPECT_EQ(info.ticks_planned, 5000u);
  fs::remove(f / kCheckpointFile);
  spit(f / kSummaryFile, "{\"complete\": false}");
  EXPECT_EQ(inspect_run_folder(f.string()).state, RunFolder::kEmpty);
}

TEST(TauLabelTest, AdaptiveOrFixedWithTheTicks) {
  EXPECT_EQ(tau_label(true, 256), "adaptive");
  EXPECT_EQ(tau_label(false, 256), "fixed-256");
  EXPECT_EQ(tau_label("adaptive"), "adaptive");
  EXPECT_EQ(tau_label("256"), "fixed-256");
  EXPECT_EQ(fixed_tau_of_label("fixed-256"), 256u);
  EXPECT_EQ(fixed_tau_of_label("adaptive"), 0u);
  EXPECT_EQ(fixed_tau_of_label("fixed-"), 0u);
  EXPECT_EQ(fixed_tau_of_label("fixed-25x"), 0u);
}

// The names are part of the output format: folders written earlier (such as
// the grids kept in docs/results/) must still be found.
TEST(RunFolderLayoutTest, FileNamesAsWritten) {
  EXPECT_STREQ(kSummaryFile, "summary.json");
  EXPECT_STREQ(kCheckpointFile, "checkpoint.pb");
  EXPECT_STREQ(kTimeseriesFile, "timeseries.csv");
  EXPECT_STREQ(kEvaluationsFile, "evaluations.csv");
  EXPECT_STREQ(kRunLogFile, "run.log");
  EXPECT_STREQ(kTauDirPrefix, "tau-");
  EXPECT_STREQ(kSeedDirPrefix, "seed-");
}

}  // namespace
}  // namespace swarm::monitor
