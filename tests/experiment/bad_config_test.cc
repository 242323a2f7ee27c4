// A corpus of malformed experiment files, each refused with its own error.
// Each file's first line says what is expected:
//   # expect: <line> | <field or empty> | <substring of the reason>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiment/config.h"
#include "experiment/experiment.h"

namespace swarm::experiment {
namespace {
namespace fs = std::filesystem;

struct Expect {
  int line = 0;
  std::string field;
  std::string reason;
};

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\n')) s.pop_back();
  while (!s.empty() && s.front() == ' ') s.erase(s.begin());
  return s;
}

Expect read_expect(const fs::path& p) {
  std::ifstream in(p);
  std::string first;
  std::getline(in, first);
  const std::string tag = "# expect:";
  EXPECT_EQ(first.rfind(tag, 0), 0u) << p;
  std::stringstream ss(first.substr(tag.size()));
  std::string a, b, c;
  std::getline(ss, a, '|');
  std::getline(ss, b, '|');
  std::getline(ss, c);
  return {std::stoi(trim(a)), trim(b), trim(c)};
}

std::vector<fs::path> corpus() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(SWARM_BAD_CONFIGS)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(BadConfigTest, CorpusIsNotEmpty) { EXPECT_GE(corpus().size(), 12u); }

TEST(BadConfigTest, EachFileGivesItsSpecificError) {
  for (const auto& path : corpus()) {
    SCOPED_TRACE(path.filename().string());
    const Expect want = read_expect(path);
    ExperimentFile f;
    auto errors = f.load(path.string());
    if (errors.empty()) {
      experiment::Setup s;
      errors = make_setup(f, &s);
    }
    ASSERT_FALSE(errors.empty()) << "accepted";
    const auto& e = errors.front();
    EXPECT_EQ(e.file, path.string());
    EXPECT_EQ(e.line, want.line) << e.to_string();
    EXPECT_EQ(e.field, want.field) << e.to_string();
    EXPECT_NE(e.reason.find(want.reason), std::string::npos) << e.to_string();
  }
}

TEST(BadConfigTest, EveryShippedScenarioIsValid) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(SWARM_SCENARIOS)) {
    if (!e.is_regular_file()) continue;
    SCOPED_TRACE(e.path().string());
    ExperimentFile f;
    auto errors = f.load(e.path().string());
    experiment::Setup s;
    if (errors.empty()) errors = make_setup(f, &s);
    EXPECT_TRUE(errors.empty()) << to_string(errors);
    ++n;
  }
  // 3 static + 6 dynamic (paper §4), 8 gene-space and 3 tau-drift tests, 20
  // robustness scenarios (loss, bursts, gossip off, partitions, crashes).
  EXPECT_EQ(n, 40);
}

TEST(BadConfigTest, BadOverridesNameTheFlag) {
  ExperimentFile f;
  ASSERT_TRUE(f.parse("", "x").empty());
  Overrides o;
  o.tau = "often";
  o.seasons = "1,5";
  o.evaluations = "some";
  o.compress = "xz";
  const auto errors = apply_overrides(o, &f);
  ASSERT_EQ(errors.size(), 4u);
  EXPECT_EQ(errors[0].field, "--tau");
  EXPECT_EQ(errors[1].field, "--seasons");
  EXPECT_EQ(errors[2].field, "--evaluations");
  EXPECT_EQ(errors[3].field, "--compress");
}

TEST(BadConfigTest, OutputDefaultsAndOverrides) {
  ExperimentFile f;
  ASSERT_TRUE(f.parse("output { evaluations: \"none\" }\n", "x").empty());
  experiment::Setup s;
  ASSERT_TRUE(make_setup(f, &s).empty());
  EXPECT_EQ(s.outputs.evaluations, monitor::EvaluationRows::kNone);
  EXPECT_EQ(s.outputs.compress, util::Compression::kNone);
  Overrides o;
  o.evaluations = "all";
  o.compress = "zstd";
  ASSERT_TRUE(apply_overrides(o, &f).empty());
  ASSERT_TRUE(make_setup(f, &s).empty());
  EXPECT_EQ(s.outputs.evaluations, monitor::EvaluationRows::kAll);
  EXPECT_EQ(s.outputs.compress, util::Compression::kZstd);
  EXPECT_EQ(effective_experiment(s).output().compress(), "zstd");
  EXPECT_EQ(experiment::Setup{}.outputs.evaluations, monitor::EvaluationRows::kChildren);
}

TEST(BadConfigTest, DynamicScenarioSplitsRunInThirds) {
  ExperimentFile f;
  ASSERT_TRUE(f.parse("ticks: 900\nseasons: [2, 1, 3]\n", "x").empty());
  experiment::Setup s;
  ASSERT_TRUE(make_setup(f, &s).empty());
  ASSERT_EQ(s.world.schedule.size(), 3u);
  EXPECT_EQ(s.world.schedule[1].start_tick, 300u);
  EXPECT_EQ(s.world.schedule[2].start_tick, 600u);
  EXPECT_EQ(s.world.schedule[2].season, 3);
}

// Checks that only the Def structs can make (they need the defaults) land
// on the line that set the field, by the field the Def names, not by
// guessing it from the message.
TEST(BadConfigTest, DefErrorsAreLocatedByTheirField) {
  struct Case {
    const char* text;
    int line;
    const char* field;
    const char* reason;
  };
  const Case cases[] = {
      {"robots: 5\n# no walls\narena { width: 400 height: 300 obstacle { min_x: 10 min_y: 10 "
       "max_x: 390 max_y: 290 } }\n",
       3, "arena", "too small for 5 robots"},
      {"tau {\n  self_adaptive { min: 5000 }\n}\n", 2, "tau.self_adaptive.min",
       "tau_min must be <= tau_max"},
      {"evolution {\n  bounds: BOUNDED\n  sigma_floor: 0.5\n  sigma_max: 0.1\n}\n", 4,
       "evolution.sigma_max", "must be in [sigma_floor, 1e30]"},
  };
  const fs::path dir = fs::temp_directory_path() / ("def_errors_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const fs::path path = dir / "exp.txtpb";
    std::ofstream(path) << c.text;
    ExperimentFile f;
    auto errors = f.load(path.string());
    ASSERT_TRUE(errors.empty()) << to_string(errors);
    experiment::Setup s;
    errors = make_setup(f, &s);
    ASSERT_FALSE(errors.empty()) << "accepted";
    EXPECT_EQ(errors.front().line, c.line) << errors.front().to_string();
    EXPECT_EQ(errors.front().field, c.field) << errors.front().to_string();
    EXPECT_NE(errors.front().reason.find(c.reason), std::string::npos) << errors.front().to_string();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::experiment
