#include "launch/run_loop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "util/line_reader.h"
#include "util/text.h"
#include "monitor/run_folder.h"
#include "monitor/run_outputs.h"
#include "monitor/summary.h"
#include "monitor/view_file.h"
#include "launch/one_process.h"
#include "tests/slurp.h"

namespace swarm::launch {
namespace {
namespace fs = std::filesystem;

using test::slurp;

class RunLoopTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("swarm_runloop_" + std::to_string(getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // `output` adds fields to the output section, e.g. "compress: \"zstd\"".
  experiment::Setup setup(const std::string& dir, uint64_t ticks = 12000,
                      const std::string& output = "") {
    experiment::ExperimentFile f;
    const std::string text = "robots: 8\nseasons: [2, 3]\nseed: 4\nticks: " +
                             std::to_string(ticks) +
                             "\noutput { sample_step: 500 window: 2000 checkpoint_every: 2500 dir: \"" +
                             (root_ / dir).string() + "\" " + output + " }\n";
    EXPECT_TRUE(f.parse(text, "test").empty());
    experiment::Setup s;
    EXPECT_TRUE(experiment::make_setup(f, &s).empty());
    return s;
  }

  RunExit run(const experiment::Setup& s, RunOptions opt = {}) {
    opt.progress = false;
    std::ostringstream log;
    const auto rc = run_experiment(s, opt, stop_, log);
    log_ = log.str();
    return rc;
  }

  fs::path root_;
  std::atomic<bool> stop_{false};
  std::string log_;
};

TEST_F(RunLoopTest, CompleteRunWritesParsableOutputs) {
  const auto s = setup("a");
  ASSERT_EQ(run(s), kRunComplete) << log_;
  const auto ts = slurp(root_ / "a" / "timeseries.csv");
  EXPECT_EQ(ts.rfind(monitor::RunOutputs::timeseries_header(), 0), 0u);
  EXPECT_EQ(std::count(ts.begin(), ts.end(), '\n'), 1 + 12000 / 500);
  const auto ev = slurp(root_ / "a" / "evaluations.csv");
  EXPECT_EQ(ev.rfind(monitor::RunOutputs::evaluations_header(), 0), 0u);
  EXPECT_GT(std::count(ev.begin(), ev.end(), '\n'), 8);
  proto::RunSummary sum;
  ASSERT_EQ(monitor::from_json(slurp(root_ / "a" / "summary.json"), &sum), "");
  EXPECT_TRUE(sum.complete());
  EXPECT_EQ(sum.ticks_done(), 12000u);
  EXPECT_EQ(sum.seed(), 4u);
  EXPECT_EQ(sum.phases_size(), 2);
  EXPECT_EQ(sum.phases(1).season(), 3);
  EXPECT_EQ(sum.config().robots(), 8u);
  EXPECT_GT(sum.ticks_per_second(), 0.0);
  EXPECT_EQ(monitor::inspect_run_folder((root_ / "a").string()).state,
            monitor::RunFolder::kComplete);
}

TEST_F(RunLoopTest, StopThenResumeGivesTheSameFilesAsOneRun) {
  ASSERT_EQ(run(setup("whole")), kRunComplete) << log_;
  const auto s = setup("parts");
  RunOptions opt;
  opt.stop_at_tick = 4321;  // between checkpoints and samples on purpose
  ASSERT_EQ(run(s, opt), kRunStopped) << log_;
  EXPECT_EQ(monitor::inspect_run_folder(s.out_dir).state, monitor::RunFolder::kPartial);
  // A partial folder is not started over by accident.
  EXPECT_EQ(run(s), kRunRefused);
  RunOptions resume;
  resume.resume = true;
  ASSERT_EQ(run(s, resume), kRunComplete) << log_;
  for (const char* f : {"timeseries.csv", "evaluations.csv"}) {
    EXPECT_EQ(slurp(root_ / "whole" / f), slurp(root_ / "parts" / f)) << f;
  }
  // Resuming a complete run does nothing and succeeds.
  EXPECT_EQ(run(s, resume), kRunComplete);
}

// output { view_every: N }: a frame at tick 0 and every N ticks after, each
// the world's and the robots' state at its tick; stopped and resumed, the
// file holds that of one run, frame for frame.
TEST_F(RunLoopTest, AViewFileHoldsTheArenaEveryNTicksAndResumesAsOneRun) {
  const auto whole = setup("whole", 12000, "view_every: 500 compress: \"zstd\"");
  ASSERT_EQ(run(whole), kRunComplete) << log_;
  monitor::ViewReader r;
  ASSERT_EQ(r.open(whole.out_dir), "");
  EXPECT_EQ(r.header().robots(), 8u);
  EXPECT_EQ(r.header().every(), 500u);
  EXPECT_EQ(r.shape().width, static_cast<float>(whole.world.arena.width));
  OneProcessSwarm same(whole, nullptr);
  ArenaView v;
  std::string why;
  uint64_t frames = 0;
  while (r.next(&v, &why)) {
    ASSERT_EQ(v.tick, 500 * frames);
    while (same.tick() < v.tick) same.step();
    ASSERT_EQ(v.bodies.size(), 8u);
    ASSERT_EQ(v.minds.size(), 8u);
    for (size_t i = 0; i < 8; ++i) {
      EXPECT_EQ(v.bodies[i].x, static_cast<float>(same.world().poses()[i].x));
      EXPECT_EQ(v.minds[i].tau, same.robot(i).tau());
    }
    EXPECT_EQ(v.plants.size(), same.world().plants().size());
    ++frames;
  }
  EXPECT_EQ(why, "");
  EXPECT_EQ(frames, 12000 / 500 + 1);

  const auto parts = setup("parts", 12000, "view_every: 500 compress: \"zstd\"");
  RunOptions opt;
  opt.stop_at_tick = 4321;
  ASSERT_EQ(run(parts, opt), kRunStopped) << log_;
  RunOptions resume;
  resume.resume = true;
  ASSERT_EQ(run(parts, resume), kRunComplete) << log_;
  // Decoded: the stop ends a zstd frame the whole run does not have.
  monitor::ViewReader ra, rb;
  ASSERT_EQ(ra.open(whole.out_dir), "");
  ASSERT_EQ(rb.open(parts.out_dir), "");
  ArenaView va, vb;
  uint64_t n = 0;
  while (ra.next(&va, &why)) {
    ASSERT_TRUE(rb.next(&vb, &why)) << "frame " << n << ": " << why;
    ASSERT_EQ(va, vb) << "frame " << n;
    ++n;
  }
  EXPECT_FALSE(rb.next(&vb, &why));
  EXPECT_EQ(n, frames);
}

// Views only in the spans asked for, and the same frames there as a run
// with views all along.
TEST_F(RunLoopTest, ViewSpansKeepOnlyTheirTicks) {
  const auto s = setup("spans", 6000, "view_every: 100 view_spans { first_tick: 0 last_tick: 300 } "
                                      "view_spans { first_tick: 5750 last_tick: 6000 }");
  ASSERT_EQ(run(s), kRunComplete) << log_;
  const auto all = setup("all", 6000, "view_every: 100");
  ASSERT_EQ(run(all), kRunComplete) << log_;
  monitor::ViewReader r, ra;
  ASSERT_EQ(r.open(s.out_dir), "");
  ASSERT_EQ(ra.open(all.out_dir), "");
  ArenaView v, va;
  std::string why;
  std::vector<uint64_t> ticks;
  while (r.next(&v, &why)) {
    while (ra.next(&va, &why) && va.tick < v.tick) {
    }
    ASSERT_EQ(va, v) << "tick " << v.tick;
    ticks.push_back(v.tick);
  }
  EXPECT_EQ(why, "");
  EXPECT_EQ(ticks, (std::vector<uint64_t>{0, 100, 200, 300, 5800, 5900, 6000}));
}

// Every line of a run file, plain or .zst, as one string.
std::string read_lines(const fs::path& path) {
  util::LineReader r;
  if (auto e = r.open(path.string()); !e.empty()) return "open error: " + e;
  std::string all, line;
  while (r.next(&line)) all += line + "\n";
  return r.error().empty() ? all : all + "read error: " + r.error();
}

// zstd frames end at every checkpoint and at the stop; resume cuts the file
// back to the checkpoint's frame boundary. What it decodes to is the plain
// file of an uninterrupted run, byte for byte.
TEST_F(RunLoopTest, ZstdStopThenResumeReadsBackAsAPlainRun) {
  ASSERT_EQ(run(setup("plain", 12000, "evaluations: \"all\"")), kRunComplete) << log_;
  const auto s = setup("zstd", 12000, "evaluations: \"all\" compress: \"zstd\"");
  RunOptions opt;
  opt.stop_at_tick = 4321;
  ASSERT_EQ(run(s, opt), kRunStopped) << log_;
  // A kill -9 after the stop's checkpoint: an unfinished frame at the end.
  {
    std::ofstream junk(root_ / "zstd" / "evaluations.csv.zst", std::ios::binary | std::ios::app);
    junk << std::string("\x28\xb5\x2f\xfd\x04\x58half a frame", 16);
  }
  RunOptions resume;
  resume.resume = true;
  ASSERT_EQ(run(s, resume), kRunComplete) << log_;
  EXPECT_FALSE(fs::exists(root_ / "zstd" / "evaluations.csv"));
  const auto plain = slurp(root_ / "plain" / "evaluations.csv");
  EXPECT_GT(std::count(plain.begin(), plain.end(), '\n'), 100);
  EXPECT_EQ(read_lines(root_ / "zstd" / "evaluations.csv"), plain);
  EXPECT_EQ(slurp(root_ / "zstd" / "timeseries.csv"), slurp(root_ / "plain" / "timeseries.csv"));
}

// The same seed with all, children and none: children are exactly the
// is_child = 1 rows of all; none writes no file.
TEST_F(RunLoopTest, EvaluationsModeKeepsAllChildrenOrNoRows) {
  ASSERT_EQ(run(setup("all", 6000, "evaluations: \"all\"")), kRunComplete) << log_;
  ASSERT_EQ(run(setup("children", 6000, "evaluations: \"children\"")), kRunComplete) << log_;
  ASSERT_EQ(run(setup("none", 6000, "evaluations: \"none\"")), kRunComplete) << log_;
  std::istringstream all(slurp(root_ / "all" / "evaluations.csv"));
  std::string line, children_of_all;
  int rows = 0, children = 0;
  std::getline(all, line);
  children_of_all = line + "\n";
  while (std::getline(all, line)) {
    ++rows;
    if (util::split(line, ',').at(5) == "1") {  // is_child
      ++children;
      children_of_all += line + "\n";
    }
  }
  EXPECT_GT(children, 0);
  EXPECT_LT(children, rows);
  EXPECT_EQ(slurp(root_ / "children" / "evaluations.csv"), children_of_all);
  EXPECT_FALSE(fs::exists(root_ / "none" / "evaluations.csv"));
  EXPECT_FALSE(fs::exists(root_ / "none" / "evaluations.csv.zst"));
  EXPECT_EQ(slurp(root_ / "none" / "timeseries.csv"), slurp(root_ / "all" / "timeseries.csv"));
}

TEST_F(RunLoopTest, ResumeRefusesAnotherSetup) {
  auto s = setup("x");
  RunOptions opt;
  opt.stop_at_tick = 3000;
  ASSERT_EQ(run(s, opt), kRunStopped);
  s.robot.evolution.rho = 0.25;
  RunOptions resume;
  resume.resume = true;
  EXPECT_EQ(run(s, resume), kRunRefused);
  EXPECT_NE(log_.find("another experiment"), std::string::npos) << log_;
}

TEST_F(RunLoopTest, CompleteRunIsNotOverwrittenWithoutForce) {
  const auto s = setup("c", 2000);
  ASSERT_EQ(run(s), kRunComplete);
  EXPECT_EQ(run(s), kRunRefused);
  RunOptions force;
  force.force = true;
  EXPECT_EQ(run(s, force), kRunComplete);
}

// A folder with only a run's CSVs (no checkpoint, no complete summary):
// refused without --force; the sweep's --resume starts it over.
TEST_F(RunLoopTest, LeftoverRunFilesAreNotOverwrittenWithoutForce) {
  const auto s = setup("d", 2000);
  fs::create_directories(s.out_dir);
  std::ofstream(fs::path(s.out_dir) / monitor::kTimeseriesFile) << "mine\n";
  EXPECT_EQ(run(s), kRunRefused);
  EXPECT_NE(log_.find("no run to resume"), std::string::npos) << log_;
  std::ifstream in(fs::path(s.out_dir) / monitor::kTimeseriesFile);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "mine");
  RunOptions resume;
  resume.resume = true;
  EXPECT_EQ(run(s, resume), kRunComplete);
}

}  // namespace
}  // namespace swarm::launch
