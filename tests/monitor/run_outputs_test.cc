#include "monitor/run_outputs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "tests/slurp.h"

namespace swarm::monitor {
namespace {
namespace fs = std::filesystem;

using test::slurp;

// Every row, plain: the reports below are re-evaluations (is_child false).
const OutputDef kAll{EvaluationRows::kAll, util::Compression::kNone};

class RunOutputsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("swarm_outputs_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RunOutputsTest, WritesHeadersAndRows) {
  RunOutputs out;
  ASSERT_EQ(out.open(dir_.string(), kAll, false, {}), "");
  Sample s;
  s.tick = 10;
  s.fitness = 1.25;
  out.write_sample(s);
  EvaluationReport r;
  r.robot_id = 3;
  r.fitness = 0.1;
  out.write_evaluation(r);
  out.close();
  const auto ts = slurp(dir_ / "timeseries.csv");
  EXPECT_EQ(ts.rfind(RunOutputs::timeseries_header(), 0), 0u);
  EXPECT_NE(ts.find("\n10,1,1.25,"), std::string::npos) << ts;
  const auto ev = slurp(dir_ / "evaluations.csv");
  EXPECT_NE(ev.find("\n3,0,0,0.10000000000000001,"), std::string::npos) << ev;
}

TEST_F(RunOutputsTest, ResumeTruncatesToCheckpointOffsets) {
  OutputOffsets at;
  {
    RunOutputs out;
    ASSERT_EQ(out.open(dir_.string(), kAll, false, {}), "");
    EvaluationReport r;
    r.robot_id = 1;
    out.write_evaluation(r);
    at = out.flush();
    r.robot_id = 2;  // written after the checkpoint: must vanish on resume
    out.write_evaluation(r);
  }
  RunOutputs out;
  ASSERT_EQ(out.open(dir_.string(), kAll, true, at), "");
  EvaluationReport r;
  r.robot_id = 7;
  out.write_evaluation(r);
  out.close();
  const auto ev = slurp(dir_ / "evaluations.csv");
  EXPECT_NE(ev.find("\n1,"), std::string::npos);
  EXPECT_EQ(ev.find("\n2,"), std::string::npos) << ev;
  EXPECT_NE(ev.find("\n7,"), std::string::npos);
}

TEST_F(RunOutputsTest, ResumeRefusesFileShorterThanCheckpoint) {
  RunOutputs out;
  ASSERT_EQ(out.open(dir_.string(), kAll, false, {}), "");
  out.close();
  EXPECT_NE(out.open(dir_.string(), kAll, true, {1000000, 1000000}), "");
}

// 10 reports, every third a child: all = 10 rows, children = 4, none = no file.
TEST_F(RunOutputsTest, EvaluationsModeChoosesTheRows) {
  for (auto mode : {EvaluationRows::kAll, EvaluationRows::kChildren, EvaluationRows::kNone}) {
    const fs::path dir = dir_ / evaluation_rows_name(mode);
    RunOutputs out;
    ASSERT_EQ(out.open(dir.string(), {mode, util::Compression::kNone}, false, {}), "");
    for (uint32_t i = 0; i < 10; ++i) {
      EvaluationReport r;
      r.robot_id = i;
      r.is_child = i % 3 == 0;
      out.write_evaluation(r);
    }
    out.close();
    const auto ev = slurp(dir / "evaluations.csv");
    const auto lines = std::count(ev.begin(), ev.end(), '\n');
    switch (mode) {
      case EvaluationRows::kAll: EXPECT_EQ(lines, 1 + 10); break;
      case EvaluationRows::kChildren: EXPECT_EQ(lines, 1 + 4); break;
      case EvaluationRows::kNone: EXPECT_FALSE(fs::exists(dir / "evaluations.csv")); break;
    }
    EXPECT_TRUE(fs::exists(dir / "timeseries.csv"));
  }
}

TEST_F(RunOutputsTest, ZstdCompressesEvaluationsOnly) {
  RunOutputs out;
  ASSERT_EQ(out.open(dir_.string(), {EvaluationRows::kAll, util::Compression::kZstd}, false, {}), "");
  out.close();
  EXPECT_TRUE(fs::exists(dir_ / "evaluations.csv.zst"));
  EXPECT_FALSE(fs::exists(dir_ / "evaluations.csv"));
  EXPECT_EQ(slurp(dir_ / "timeseries.csv"), RunOutputs::timeseries_header());
}

TEST(EvaluationRowsTest, NamesRoundTrip) {
  for (auto r : {EvaluationRows::kAll, EvaluationRows::kChildren, EvaluationRows::kNone}) {
    EvaluationRows back;
    ASSERT_TRUE(parse_evaluation_rows(evaluation_rows_name(r), &back));
    EXPECT_EQ(back, r);
  }
  EvaluationRows r;
  EXPECT_FALSE(parse_evaluation_rows("parents", &r));
}

}  // namespace
}  // namespace swarm::monitor
