// swarm_report --phylogeny on real runs made here with the one-process
// runner: every child's ancestors are rows, the roots are the robots x mu
// initial genomes, and a child's origin_time is the tick its evaluation
// began (the end of its robot's evaluation before it).
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "launch/run_loop.h"
#include "monitor/summary.h"
#include "report/phylogeny.h"
#include "report/run_commands.h"
#include "tests/slurp.h"
#include "util/line_reader.h"
#include "util/text.h"

namespace swarm::report {
namespace {
namespace fs = std::filesystem;

struct Taxon {
  std::vector<uint64_t> ancestors;  // empty: [none]
  std::string origin, tau;
  uint64_t robot = 0;
};

// phylogeny.csv's rows by id; a quoted field holds the commas of "[a,b]".
std::map<uint64_t, Taxon> read_phylogeny(const std::string& text, std::string* header) {
  std::map<uint64_t, Taxon> rows;
  std::istringstream in(text);
  std::getline(in, *header);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f(1);
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) f.emplace_back();
      else f.back() += c;
    }
    EXPECT_EQ(f.size(), 7u) << line;
    if (f.size() != 7) continue;
    Taxon t;
    EXPECT_EQ(f[1].front(), '[') << line;
    if (f[1] != "[none]") {
      for (const std::string& a : util::split(f[1].substr(1, f[1].size() - 2), ',')) {
        uint64_t id = 0;
        EXPECT_TRUE(util::parse_u64(a, &id)) << line;
        t.ancestors.push_back(id);
      }
    }
    t.origin = f[2];
    EXPECT_EQ(f[3], "") << line;  // destruction_time: unknown
    EXPECT_TRUE(util::parse_u64(f[4], &t.robot)) << line;
    t.tau = f[5];
    uint64_t id = 0;
    EXPECT_TRUE(util::parse_u64(f[0], &id)) << line;
    EXPECT_TRUE(rows.emplace(id, t).second) << "id " << id << " twice";
  }
  return rows;
}

class PhylogenyRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("swarm_phylogeny_run_" + std::to_string(getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // 6 robots for 40,000 ticks, writing into root_ / `dir`; `output` adds to
  // the output section. The phylogeny's rows by id.
  std::map<uint64_t, Taxon> run_and_export(const std::string& dir, const std::string& output) {
    run_dir_ = (root_ / dir).string();
    experiment::ExperimentFile f;
    const std::string text = "robots: 6\nticks: 40000\nseed: 5\noutput { sample_step: 1000 window: 2000 dir: \"" +
                             run_dir_ + "\" " + output + " }\n";
    EXPECT_TRUE(f.parse(text, "test").empty());
    experiment::Setup s;
    EXPECT_TRUE(experiment::make_setup(f, &s).empty());
    launch::RunOptions opt;
    opt.progress = false;
    std::ostringstream log;
    const std::atomic<bool> stop{false};
    EXPECT_EQ(launch::run_experiment(s, opt, stop, log), launch::kRunComplete) << log.str();
    std::ostringstream out, err;
    EXPECT_EQ(phylogeny_command(run_dir_, "", out, err), 0) << err.str();
    EXPECT_EQ(err.str(), "");  // summary.json is there, and no parent lacks a row
    printed_ = out.str();
    std::string header;
    auto rows = read_phylogeny(test::slurp(fs::path(run_dir_) / "phylogeny.csv"), &header);
    EXPECT_EQ(header + "\n", Phylogeny::kHeader);
    return rows;
  }

  // The run's evaluation rows, each as its fields.
  std::vector<std::vector<std::string>> evaluations() {
    util::LineReader in;
    EXPECT_EQ(in.open(run_dir_ + "/evaluations.csv"), "");
    std::vector<std::vector<std::string>> rows;
    std::string line;
    in.next(&line);  // the header
    while (in.next(&line)) rows.push_back(util::split(line, ','));
    EXPECT_EQ(in.error(), "");
    return rows;
  }

  fs::path root_;
  std::string run_dir_, printed_;
};

// The test: with every child row written (the default output, here
// compressed), every ancestor is a row and the roots are robots x mu.
TEST_F(PhylogenyRunTest, EveryAncestorIsARowAndTheRootsAreTheInitialGenomes) {
  const auto rows = run_and_export("children", "compress: \"zstd\"");
  proto::RunSummary sum;
  ASSERT_EQ(monitor::from_json(test::slurp(fs::path(run_dir_) / "summary.json"), &sum), "");
  const uint64_t initial = uint64_t{sum.robots()} * sum.config().evolution().mu();
  ASSERT_EQ(initial, 18u);
  const auto children = evaluations();
  ASSERT_GT(children.size(), 100u);  // enough children to mean something
  uint64_t roots = 0, with_ancestors = 0;
  for (const auto& [id, t] : rows) {
    if (t.ancestors.empty()) {
      ++roots;
      EXPECT_EQ(t.origin, "0") << id;  // a root, not a parent whose row is missing
      EXPECT_LE(id & ((uint64_t{1} << kGenomeSerialBits) - 1), 3u) << id;
      EXPECT_EQ(t.tau, "") << id;  // never evaluated as a child: output "children" has no row of it
      continue;
    }
    ++with_ancestors;
    EXPECT_LE(t.ancestors.size(), 2u);
    for (uint64_t a : t.ancestors) {
      const auto it = rows.find(a);
      ASSERT_NE(it, rows.end()) << "ancestor " << a << " of " << id << " has no row";
      uint64_t born = 0, parent_born = 0;
      ASSERT_TRUE(util::parse_u64(t.origin, &born) && util::parse_u64(it->second.origin, &parent_born));
      EXPECT_LT(parent_born, born) << a << " -> " << id;
    }
    EXPECT_EQ(t.robot, robot_of_genome(id));
  }
  EXPECT_EQ(roots, initial);
  EXPECT_EQ(with_ancestors, children.size());
  EXPECT_EQ(rows.size(), initial + children.size());
  EXPECT_EQ(printed_, "phylogeny: " + std::to_string(rows.size()) + " rows (18 roots, " +
                          std::to_string(children.size()) + " children, 0 parents without a row) -> " + run_dir_ +
                          "/phylogeny.csv\n");
}

// With every evaluation written, each robot's evaluations follow each other
// without a gap: a child's origin_time is the tick of its robot's row before
// it, and an initial genome's tau is that of its first evaluation.
TEST_F(PhylogenyRunTest, AChildIsBornWhenItsRobotsEvaluationBeforeItEnds) {
  const auto rows = run_and_export("all", "evaluations: \"all\"");
  std::map<uint64_t, std::string> last_tick;  // robot -> the tick of its latest row
  uint64_t children = 0;
  std::set<uint64_t> initial;  // initial genomes with an evaluation row
  for (const auto& f : evaluations()) {
    ASSERT_EQ(f.size(), 12u);
    uint64_t robot = 0, id = 0;
    ASSERT_TRUE(util::parse_u64(f[0], &robot) && util::parse_u64(f[6], &id));
    const auto it = rows.find(id);
    ASSERT_NE(it, rows.end()) << "genome " << id << " has no row";
    if (f[5] == "1") {
      ++children;
      ASSERT_TRUE(last_tick.count(robot)) << "a child before its robot's initial genomes";
      EXPECT_EQ(it->second.origin, last_tick[robot]) << "child " << id;
    } else if (f[7] == "0") {  // an initial genome's evaluation: the same tau as its first
      EXPECT_EQ(it->second.tau, f[2]) << "initial genome " << id;
      EXPECT_EQ(it->second.origin, "0") << "initial genome " << id;
      initial.insert(id);
    }
    last_tick[robot] = f[1];
  }
  EXPECT_GT(children, 100u);
  EXPECT_EQ(initial.size(), 18u);  // every initial genome was evaluated first
}

}  // namespace
}  // namespace swarm::report
