#include "sweep/sweep_plan.h"
#include "sweep/sweep_run.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "monitor/run_folder.h"
#include "tests/slurp.h"

namespace swarm::sweep {
namespace {
namespace fs = std::filesystem;

using test::slurp;

void spit(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

class SweepTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("swarm_sweep_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    def_.out = (dir_ / "grid").string();
    def_.scenario_dir = (dir_ / "scenarios").string();
    def_.runner = (dir_ / "fake_run.sh").string();
    def_.scenarios = {"season1", "dynamic123"};
    def_.taus = {"64", "adaptive"};
    def_.seeds = {1, 2};
    def_.jobs = 2;
    for (const auto& s : def_.scenarios) spit(dir_ / "scenarios" / (s + ".txtpb"), "");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A stand-in for swarm_run: records its arguments, writes a complete
  // summary.json into --out and exits 0, except for seed `fail_seed` (exit 1).
  void write_fake_runner(const std::string& fail_seed) {
    spit(def_.runner,
         "#!/bin/bash\n"
         "out=''; seed=''; resume=0\n"
         "echo \"fake runner: $*\" >&2\n"
         "while [ $# -gt 0 ]; do\n"
         "  case \"$1\" in\n"
         "    --out) out=\"$2\"; shift ;;\n"
         "    --seed) seed=\"$2\"; shift ;;\n"
         "    --resume) resume=1 ;;\n"
         "  esac\n"
         "  shift\n"
         "done\n"
         "mkdir -p \"$out\"\n"
         "echo $resume > \"$out/resumed\"\n"
         "if [ \"$seed\" = '" + fail_seed + "' ]; then echo 'fake failure' >&2; exit 1; fi\n"
         "printf '{\"seed\": %s, \"complete\": true, \"ticks_planned\": 1000}' \"$seed\" "
         "> \"$out/summary.json\"\n");
    fs::permissions(def_.runner, fs::perms::owner_all);
  }

  // A stand-in that runs until SIGTERM, then writes checkpoint.pb and exits 130.
  void write_slow_runner() {
    spit(def_.runner,
         "#!/bin/bash\n"
         "out=''\n"
         "while [ $# -gt 0 ]; do\n"
         "  case \"$1\" in --out) out=\"$2\"; shift ;; esac\n"
         "  shift\n"
         "done\n"
         "mkdir -p \"$out\"\n"
         "trap 'kill $pid 2>/dev/null; touch \"$out/checkpoint.pb\"; exit 130' TERM\n"
         "sleep 30 & pid=$!\n"
         "touch \"$out/started\"\n"
         "wait $pid\n");
    fs::permissions(def_.runner, fs::perms::owner_all);
  }

  void write_summary(const RunSpec& r, bool complete) {
    spit(fs::path(r.dir) / "summary.json",
         std::string("{\"complete\": ") + (complete ? "true" : "false") +
             ", \"ticks_planned\": 1000}");
  }

  fs::path dir_;
  SweepDef def_;
};

TEST(SweepParseTest, SeedRangeExpandsInclusive) {
  std::vector<uint64_t> s;
  ASSERT_EQ(parse_seeds("1-5", &s), "");
  EXPECT_EQ(s, (std::vector<uint64_t>{1, 2, 3, 4, 5}));
}

TEST(SweepParseTest, SeedListKeepsOrderAndDropsDuplicates) {
  std::vector<uint64_t> s;
  ASSERT_EQ(parse_seeds("7,1,2", &s), "");
  EXPECT_EQ(s, (std::vector<uint64_t>{7, 1, 2}));
  ASSERT_EQ(parse_seeds("1-3, 8,2,10-11", &s), "");
  EXPECT_EQ(s, (std::vector<uint64_t>{1, 2, 3, 8, 10, 11}));
}

TEST(SweepParseTest, BadSeedListsAreRefusedWithTheItem) {
  std::vector<uint64_t> s;
  EXPECT_NE(parse_seeds("", &s), "");
  EXPECT_NE(parse_seeds("5-1", &s).find("backwards"), std::string::npos);
  EXPECT_NE(parse_seeds("1,x", &s).find("'x'"), std::string::npos);
  EXPECT_NE(parse_seeds("1,,2", &s).find("empty"), std::string::npos);
  EXPECT_NE(parse_seeds("1-", &s), "");
  EXPECT_NE(parse_seeds("-3", &s), "");
  EXPECT_NE(parse_seeds("1-100000000", &s).find("more than"), std::string::npos);
}

TEST(SweepParseTest, ScenarioGroupsExpandToThePaperGrid) {
  std::vector<std::string> s;
  ASSERT_EQ(parse_scenarios("static", &s), "");
  EXPECT_EQ(s, kStaticScenarios);
  ASSERT_EQ(parse_scenarios("all", &s), "");
  EXPECT_EQ(s.size(), 9u);
  EXPECT_EQ(s.front(), "season1");
  EXPECT_EQ(s.back(), "dynamic321");
  ASSERT_EQ(parse_scenarios("season2,dynamic,season2", &s), "");
  ASSERT_EQ(s.size(), 7u);
  EXPECT_EQ(s[0], "season2");
  EXPECT_EQ(s[1], "dynamic123");
  EXPECT_NE(parse_scenarios("../etc", &s), "");
  EXPECT_NE(parse_scenarios("season1,", &s), "");
}

TEST(SweepParseTest, TausAreAdaptiveOrPositiveTicks) {
  std::vector<std::string> t;
  ASSERT_EQ(parse_taus("064,adaptive,2048", &t), "");
  EXPECT_EQ(t, (std::vector<std::string>{"64", "adaptive", "2048"}));
  EXPECT_NE(parse_taus("0", &t), "");
  EXPECT_NE(parse_taus("fast", &t).find("'fast'"), std::string::npos);
  EXPECT_EQ(monitor::tau_label("adaptive"), "adaptive");
  EXPECT_EQ(monitor::tau_label("256"), "fixed-256");
}

TEST_F(SweepTest, GridIsScenarioThenTauThenSeed) {
  const auto runs = expand_grid(def_);
  ASSERT_EQ(runs.size(), 8u);
  EXPECT_EQ(runs[0].scenario, "season1");
  EXPECT_EQ(runs[0].tau, "64");
  EXPECT_EQ(runs[0].seed, 1u);
  EXPECT_EQ(runs[1].seed, 2u);
  EXPECT_EQ(runs[2].tau, "adaptive");
  EXPECT_EQ(runs[4].scenario, "dynamic123");
  EXPECT_EQ(runs[7].dir, (dir_ / "grid" / "dynamic123" / "tau-adaptive" / "seed-2").string());
  EXPECT_EQ(runs[0].dir, (dir_ / "grid" / "season1" / "tau-fixed-64" / "seed-1").string());
}

TEST_F(SweepTest, MissingScenarioFileIsNamed) {
  EXPECT_EQ(check_scenarios(def_), "");
  def_.scenarios.push_back("season9");
  const std::string e = check_scenarios(def_);
  EXPECT_NE(e.find("season9"), std::string::npos);
  EXPECT_NE(e.find(def_.scenario_dir), std::string::npos);
}

TEST_F(SweepTest, ScenarioDirIsFoundBesideOrThroughTheBuildCache) {
  const fs::path exe = dir_ / "build" / "launch";
  fs::create_directories(exe);
  auto c = scenario_dir_candidates(exe.string());
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0], (fs::current_path() / "launch" / "scenarios").string());
  EXPECT_EQ(c[1], (dir_ / "launch" / "scenarios").string());
  spit(dir_ / "build" / "CMakeCache.txt",
       "# cache\nCMAKE_HOME_DIRECTORY:INTERNAL=/src/swarm\nOTHER:STRING=x\n");
  c = scenario_dir_candidates(exe.string());
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[2], "/src/swarm/launch/scenarios");
}

TEST_F(SweepTest, CommandResumesOnlyPartialRuns) {
  const RunSpec r = expand_grid(def_)[0];
  const auto fresh = build_command(def_, r, false);
  const std::vector<std::string> want = {def_.runner,
                                         "--config",
                                         (dir_ / "scenarios" / "season1.txtpb").string(),
                                         "--tau",
                                         "64",
                                         "--seed",
                                         "1",
                                         "--out",
                                         r.dir,
                                         "--quiet"};
  EXPECT_EQ(fresh, want);
  def_.ticks = 5000;
  const auto resumed = build_command(def_, r, true);
  EXPECT_EQ(resumed.back(), "--resume");
  EXPECT_NE(std::find(resumed.begin(), resumed.end(), "5000"), resumed.end());
}

TEST_F(SweepTest, CommandPassesTheOutputChoicesOn) {
  const RunSpec r = expand_grid(def_)[0];
  def_.evaluations = "none";
  def_.compress = "zstd";
  const auto argv = build_command(def_, r, false);
  const auto at = std::find(argv.begin(), argv.end(), "--evaluations");
  ASSERT_NE(at, argv.end());
  EXPECT_EQ(*(at + 1), "none");
  EXPECT_EQ(*(at + 2), "--compress");
  EXPECT_EQ(*(at + 3), "zstd");
}

TEST(SweepShellTest, QuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(shell_quote("/a/b-c_1.txt"), "/a/b-c_1.txt");
  EXPECT_EQ(shell_quote("a b"), "'a b'");
  EXPECT_EQ(shell_quote("it's"), "'it'\"'\"'s'");
  EXPECT_EQ(shell_quote(""), "''");
  EXPECT_EQ(shell_join({"x", "a b"}), "x 'a b'");
}

TEST_F(SweepTest, PlanSkipsCompleteAndResumesPartial) {
  const auto runs = expand_grid(def_);
  write_summary(runs[0], true);
  spit(fs::path(runs[1].dir) / "checkpoint.pb", "x");
  def_.ticks = 2000;  // differs from the complete run's 1000: still skipped, with a warning
  const Plan plan = plan_sweep(def_);
  EXPECT_EQ(plan.total, 8);
  EXPECT_EQ(plan.skipped, 1);
  EXPECT_EQ(plan.resumed, 1);
  ASSERT_EQ(plan.pending.size(), 7u);
  EXPECT_EQ(plan.pending[0].spec.dir, runs[1].dir);
  EXPECT_TRUE(plan.pending[0].resume);
  EXPECT_FALSE(plan.pending[1].resume);
  ASSERT_EQ(plan.warnings.size(), 1u);
  EXPECT_NE(plan.warnings[0].find("1000 ticks, not 2000"), std::string::npos);
}

TEST_F(SweepTest, PrintCommandsGivesOneShellLinePerPendingRun) {
  const auto runs = expand_grid(def_);
  write_summary(runs[0], true);
  spit(fs::path(runs[1].dir) / "checkpoint.pb", "x");
  const std::string out = print_commands(def_, plan_sweep(def_));
  std::vector<std::string> lines;
  std::stringstream ss(out);
  for (std::string l; std::getline(ss, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 7u);
  EXPECT_EQ(lines[0], "mkdir -p " + runs[1].dir + " && " +
                          shell_join(build_command(def_, runs[1], true)) + " >>" + runs[1].dir +
                          "/run.log 2>&1");
  EXPECT_NE(lines[0].find("--resume"), std::string::npos);
  for (size_t i = 1; i < lines.size(); ++i) {
    EXPECT_EQ(lines[i].find("--resume"), std::string::npos) << lines[i];
  }
  EXPECT_EQ(out.find(runs[0].dir + " "), std::string::npos);  // the complete one
}

TEST_F(SweepTest, SlurmScriptHasOneArrayIndexPerPendingRun) {
  const Plan plan = plan_sweep(def_);
  const std::string s = slurm_script(def_, plan);
  EXPECT_EQ(s.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_NE(s.find("#SBATCH --array=0-7\n"), std::string::npos);
  for (size_t i = 0; i < plan.pending.size(); ++i) {
    EXPECT_NE(s.find("  " + std::to_string(i) + ") " +
                     shell_line(def_, plan.pending[i].spec, plan.pending[i].resume) + " ;;\n"),
              std::string::npos);
  }
  EXPECT_NE(s.find("esac\n"), std::string::npos);
}

TEST_F(SweepTest, RunsEveryPendingRunAndReportsTheFailure) {
  write_fake_runner("2");
  const auto runs = expand_grid(def_);
  write_summary(runs[0], true);                            // skipped
  spit(fs::path(runs[2].dir) / "checkpoint.pb", "x");     // resumed
  const Plan plan = plan_sweep(def_);
  std::atomic<bool> stop{false};
  std::ostringstream progress;
  const SweepResult r = run_sweep(def_, plan, stop, progress);
  EXPECT_EQ(r.done, 3);    // seed 1 of three (scenario, tau) pairs, one resumed
  EXPECT_EQ(r.failed, 4);  // seed 2 of each pair
  EXPECT_EQ(r.exit_status(), 1);
  const std::string p = progress.str();
  EXPECT_NE(p.find("[7/7]"), std::string::npos) << p;
  EXPECT_NE(p.find("season1 tau-adaptive seed-1: done in "), std::string::npos) << p;
  EXPECT_NE(p.find("season1 tau-adaptive seed-2: failed with exit code 1"), std::string::npos)
      << p;
  EXPECT_NE(p.find(runs[1].dir + "/run.log"), std::string::npos) << p;
  EXPECT_NE(p.find("3 done, 1 skipped (complete), 4 failed"), std::string::npos) << p;
  for (const RunSpec& run : runs) {
    if (run.dir == runs[0].dir) continue;
    const bool ok = run.seed != 2;
    EXPECT_EQ(monitor::inspect_run_folder(run.dir).state,
              ok ? monitor::RunFolder::kComplete : monitor::RunFolder::kEmpty)
        << run.dir;
    EXPECT_NE(slurp(fs::path(run.dir) / "run.log").find("fake runner: "), std::string::npos);
  }
  EXPECT_NE(slurp(fs::path(runs[3].dir) / "run.log").find("fake failure"), std::string::npos);
  EXPECT_EQ(slurp(fs::path(runs[2].dir) / "resumed"), "1\n");
  EXPECT_EQ(slurp(fs::path(runs[4].dir) / "resumed"), "0\n");
  EXPECT_FALSE(fs::exists(fs::path(runs[0].dir) / "resumed"));

  // A second sweep starts only the failed runs again.
  const Plan again = plan_sweep(def_);
  EXPECT_EQ(again.skipped, 4);
  EXPECT_EQ(again.pending.size(), 4u);
}

TEST_F(SweepTest, AllDoneExitsZero) {
  write_fake_runner("none");
  def_.jobs = 3;
  std::atomic<bool> stop{false};
  std::ostringstream progress;
  const SweepResult r = run_sweep(def_, plan_sweep(def_), stop, progress);
  EXPECT_EQ(r.done, 8);
  EXPECT_EQ(r.exit_status(), 0);
  EXPECT_EQ(plan_sweep(def_).pending.size(), 0u);
}

TEST_F(SweepTest, StopForwardsSigtermAndWaitsForCheckpoints) {
  write_slow_runner();
  const Plan plan = plan_sweep(def_);
  const auto runs = expand_grid(def_);
  std::atomic<bool> stop{false};
  std::thread stopper([&] {
    // Stop once both first runs are up (their trap is set).
    for (int i = 0; i < 500; ++i) {
      if (fs::exists(fs::path(runs[0].dir) / "started") &&
          fs::exists(fs::path(runs[1].dir) / "started")) {
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    stop.store(true);
  });
  std::ostringstream progress;
  const SweepResult r = run_sweep(def_, plan, stop, progress, "swarm_sweep --out x");
  stopper.join();
  EXPECT_EQ(r.stopped, 2);
  EXPECT_EQ(r.failed, 0);
  EXPECT_EQ(r.exit_status(), 130);
  EXPECT_EQ(monitor::inspect_run_folder(runs[0].dir).state, monitor::RunFolder::kPartial);
  EXPECT_EQ(monitor::inspect_run_folder(runs[1].dir).state, monitor::RunFolder::kPartial);
  EXPECT_FALSE(fs::exists(runs[2].dir));  // never started
  const std::string p = progress.str();
  EXPECT_NE(p.find("stopped after"), std::string::npos) << p;
  EXPECT_NE(p.find("6 not started"), std::string::npos) << p;
  EXPECT_NE(p.find("swarm_sweep --out x"), std::string::npos) << p;
  // The next sweep resumes the two.
  const Plan next = plan_sweep(def_);
  EXPECT_EQ(next.resumed, 2);
}

// The sweep's flags: each bad one is named, so that a typo is refused
// before 1,890 runs fail; the defaults come from where the program is.
TEST_F(SweepTest, FlagsAreCheckedAndDefaultsFound) {
  const std::string scen = (dir_ / "scenarios").string();
  auto load = [&](std::vector<std::string> args, SweepDef* d) {
    util::Flags flags({"out", "scenarios", "taus", "seeds", "ticks", "evaluations", "compress", "jobs",
                 "runner", "scenario-dir"},
                {});
    args.insert(args.begin(), "swarm_sweep");
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    EXPECT_EQ(flags.parse(static_cast<int>(argv.size()), argv.data()), "");
    return load_sweep_def(flags, (dir_ / "bin").string(), d);
  };
  const std::vector<std::string> ok = {"--out", "g", "--scenarios", "season1", "--scenario-dir", scen};
  SweepDef d;
  ASSERT_EQ(load(ok, &d), "");
  EXPECT_EQ(d.runner, (dir_ / "bin" / "swarm_run").string());
  EXPECT_EQ(d.scenario_dir, scen);
  EXPECT_TRUE(fs::path(d.out).is_absolute());
  EXPECT_EQ(d.ticks, 0u);
  for (const auto& [flag, value, says] :
       {std::tuple{"--ticks", "12x", "--ticks: '12x'"}, std::tuple{"--ticks", "0", "--ticks: '0'"},
        std::tuple{"--jobs", "-2", "--jobs: '-2'"},
        std::tuple{"--evaluations", "parents", "--evaluations: 'parents'"},
        std::tuple{"--compress", "gzip", "--compress: 'gzip'"},
        std::tuple{"--seeds", "3-1", "--seeds: "}}) {
    auto args = ok;
    args.insert(args.end(), {flag, value});
    SweepDef bad;
    EXPECT_NE(load(args, &bad).find(says), std::string::npos) << flag << " " << value;
  }
}

}  // namespace
}  // namespace swarm::sweep
