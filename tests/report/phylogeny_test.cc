// swarm_report --phylogeny on hand-written evaluations: the exact rows, the
// roots and the parents without a row, the two readings of one file, and
// the refusals (docs/tools.md, "Phylogeny").
#include "report/phylogeny.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "report/run_commands.h"
#include "tests/slurp.h"

namespace swarm::report {
namespace {
namespace fs = std::filesystem;

const char* kHeader =
    "robot_id,tick,tau,fitness,plants,is_child,genome_id,parent_a,parent_b,genome_fitness,"
    "genome_evaluations,cache_fill\n";
// Robot 1's genome `serial` (ids: robot_node/robot.h, next_genome_id()).
std::string g1(int serial) { return std::to_string((uint64_t{1} << 40) + static_cast<uint64_t>(serial)); }

NextLine lines_of(std::istringstream& in) {
  return [&in](std::string& l) { return static_cast<bool>(std::getline(in, l)); };
}

// scan() over `scanned`, then write() over `written` (the same file, or it
// with rows a running swarm appended since). "" or the error.
std::string phylogeny_of(Phylogeny& p, const std::string& scanned, const std::string& written, std::string* csv) {
  std::istringstream a(scanned), b(written);
  if (std::string e = p.scan(lines_of(a), "ev.csv"); !e.empty()) return e;
  std::ostringstream out;
  if (std::string e = p.write(lines_of(b), "ev.csv", out); !e.empty()) return e;
  *csv = out.str();
  return "";
}

// Two robots, mu 3. Output "all": initial genomes 1 (robot 0) and g1(1)
// have rows of their own; re-evaluations (genome 4 at 700) add nothing.
// Genome 2 and g1(2) are only parents: roots without tau or fitness; 3 and
// g1(3) appear nowhere but the swarm's size makes them roots. Parent 77 is
// serial 77 of robot 0, no initial genome, without a row: unknown. A cut
// last row (a run still writing) is ignored.
const std::string kRun = std::string(kHeader) +
                         "0,100,100,0.5,1,0,1,0,0,0.5,1,0\n" +
                         "1,150,150,0,0,0," + g1(1) + ",0,0,0,1,0\n" +
                         "0,400,300,1.25,5,1,4,1," + g1(1) + ",1.25,1,1\n" +
                         "1,500,350,2,7,1," + g1(4) + ",4,4,2,1,1\n" +
                         "0,700,300,0.75,3,0,4,1," + g1(1) + ",1,2,1\n" +
                         "0,900,200,3,6,1,5," + g1(4) + ",2,3,1,1\n" +
                         "1,950,450,1,4,1," + g1(5) + "," + g1(2) + ",77,1,1,1\n" +
                         "0,1000,1";

TEST(PhylogenyTest, OneRowPerGenomeWithAncestorsAndBirthTicks) {
  Phylogeny p(3, 2);
  std::string csv;
  ASSERT_EQ(phylogeny_of(p, kRun, kRun, &csv), "");
  const std::string want = std::string(Phylogeny::kHeader) +
                           "1,[none],0,,0,100,0.5\n"
                           "2,[none],0,,0,,\n"
                           "3,[none],0,,0,,\n" +
                           g1(1) + ",[none],0,,1,150,0\n" +
                           g1(2) + ",[none],0,,1,,\n" +
                           g1(3) + ",[none],0,,1,,\n" +
                           "77,[none],,,0,,\n"
                           "4,\"[1," + g1(1) + "]\",100,,0,300,1.25\n" +
                           g1(4) + ",[4],150,,1,350,2\n" +
                           "5,\"[" + g1(4) + ",2]\",700,,0,200,3\n" +
                           g1(5) + ",\"[" + g1(2) + ",77]\",500,,1,450,1\n";
  EXPECT_EQ(csv, want);
  EXPECT_EQ(p.counts().roots, 6u);
  EXPECT_EQ(p.counts().children, 4u);
  EXPECT_EQ(p.counts().unknown, 1u);
  EXPECT_EQ(p.counts().rows(), 11u);
  ASSERT_EQ(p.unknown().size(), 1u);
  EXPECT_EQ(p.unknown()[0], 77u);
}

// Without the swarm's size only the initial genomes the file names are
// roots; with mu 1, serial 2 (genome 2) is a parent without a row.
TEST(PhylogenyTest, RootsAreTheNamedInitialGenomesWithoutTheSwarmsSize) {
  Phylogeny p(1, 0);
  std::string csv;
  ASSERT_EQ(phylogeny_of(p, kRun, kRun, &csv), "");
  EXPECT_EQ(p.counts().roots, 2u);  // 1 and g1(1), which have rows of their own
  EXPECT_EQ(p.counts().unknown, 3u);  // 2, 77, g1(2)
  EXPECT_NE(csv.find("\n2,[none],,,0,,\n"), std::string::npos) << csv;
  EXPECT_EQ(csv.find("\n3,"), std::string::npos) << csv;
}

// The second reading stops where the first did: rows appended in between
// (a swarm still running) are not written, so every ancestor has a row.
TEST(PhylogenyTest, TheSecondReadingStopsWhereTheFirstDid) {
  const std::string complete = kRun.substr(0, kRun.rfind('\n') + 1);
  const std::string later = complete + "0,1200,300,1,1,1,6,5,5,1,1,1\n0,1500,300,1,1,1,7,6,6,1,1,1\n";
  Phylogeny p(3, 2);
  std::string once, grown;
  ASSERT_EQ(phylogeny_of(p, complete, complete, &once), "");
  ASSERT_EQ(phylogeny_of(p, complete, later, &grown), "");
  EXPECT_EQ(grown, once);
  EXPECT_EQ(grown.find("\n6,"), std::string::npos);
  // A file that lost rows in between is refused.
  const std::string shorter = complete.substr(0, complete.rfind('\n', complete.size() - 2) + 1);
  EXPECT_EQ(phylogeny_of(p, complete, shorter, &grown), "ev.csv: changed between two readings (4 child rows, then 3)");
}

TEST(PhylogenyTest, BadRowsAreNamedByLineAndColumn) {
  Phylogeny p(3, 0);
  std::string csv;
  const std::string h = kHeader;
  EXPECT_EQ(phylogeny_of(p, "", "", &csv), "ev.csv: empty (no header)");
  EXPECT_EQ(phylogeny_of(p, "robot_id,tick,tau,is_child,genome_id,parent_a,parent_b\n", "", &csv),
            "ev.csv:1: not an evaluations file: no column 'fitness' (needs robot_id, tick, tau, fitness, is_child, "
            "genome_id, parent_a, parent_b)");
  EXPECT_EQ(phylogeny_of(p, h + "0,400,3x0,1,5,1,4,1,2,1,1,1\n0,500,300,1,5,1,5,1,2,1,1,1\n", "", &csv),
            "ev.csv:2: not an evaluation row: column 'tau': '3x0' is not a whole number");
  EXPECT_EQ(phylogeny_of(p, h + "0,400,300,1,5,1,4,1,2,1,1,1\n0,500,300,fast,5,1,5,1,2,1,1,1\n\n", "", &csv),
            "ev.csv:3: not an evaluation row: column 'fitness': 'fast' is not a number");
  EXPECT_EQ(phylogeny_of(p, h + "0,400,300,1,5,2,4,1,2,1,1,1\n0,500,300,1,5,1,5,1,2,1,1,1\n", "", &csv),
            "ev.csv:2: not an evaluation row: column 'is_child': '2' is neither 0 nor 1");
  EXPECT_EQ(phylogeny_of(p, h + "0,400,300,1,5,1,4,1\n0,500,300,1,5,1,5,1,2,1,1,1\n", "", &csv),
            "ev.csv:2: not an evaluation row: expected 12 fields as in the header, found 8");
  EXPECT_EQ(phylogeny_of(p, h + "0,200,300,1,5,1,4,1,2,1,1,1\n", "", &csv),
            "ev.csv:2: not an evaluation row: column 'tick': 200 is before an evaluation of tau 300 ticks could end");
  EXPECT_EQ(phylogeny_of(p, h + "0,400,300,1,5,1,4,0,2,1,1,1\n", "", &csv),
            "ev.csv:2: not an evaluation row: a child row with parent 0 (no genome has id 0)");
  EXPECT_EQ(phylogeny_of(p, h + "0,400,300,1,5,1,4,1,2,1,1,1\n0,900,300,1,5,1,4,1,2,1,1,1\n", "", &csv),
            "ev.csv: genome 4 has two child rows (a genome is evaluated as a child once: two runs' rows in one file?)");
}

// The command on run folders: where it writes, what it prints and warns,
// and what it refuses with which exit status.
class PhylogenyCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("swarm_phylogeny_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  int run(const std::string& run_dir, const std::string& out_file = "") {
    std::ostringstream out, err;
    const int rc = phylogeny_command(run_dir, out_file, out, err);
    out_ = out.str();
    err_ = err.str();
    return rc;
  }
  fs::path dir_;
  std::string out_, err_;
};

TEST_F(PhylogenyCommandTest, WritesTheRunFoldersPhylogenyAndSaysWhatItHolds) {
  write("evaluations.csv", kRun);
  ASSERT_EQ(run(dir_.string()), 0) << err_;
  const std::string file = (dir_ / "phylogeny.csv").string();
  EXPECT_EQ(out_, "phylogeny: 9 rows (4 roots, 4 children, 1 parents without a row) -> " + file + "\n");
  // No summary.json: mu 3, and the roots are 1, 2, g1(1), g1(2).
  EXPECT_NE(err_.find("summary.json: no such file"), std::string::npos) << err_;
  EXPECT_NE(err_.find("warning: 1 parent(s) have no row of their own and are no initial genome (first: 77)"),
            std::string::npos)
      << err_;
  const std::string csv = test::slurp(file);
  EXPECT_EQ(csv.rfind(Phylogeny::kHeader, 0), 0u);
  const std::string child_row = g1(4) + ",[4],150,,1,350,2\n";  // "\n" + g1(4): GCC 12's false -Wrestrict
  EXPECT_NE(csv.find(child_row), std::string::npos) << csv;
  EXPECT_FALSE(fs::exists(file + ".tmp"));
  // --out elsewhere; never over the run's own evaluations.
  ASSERT_EQ(run(dir_.string(), (dir_ / "p2.csv").string()), 0) << err_;
  EXPECT_EQ(test::slurp(dir_ / "p2.csv"), csv);
  EXPECT_EQ(run(dir_.string(), (dir_ / "evaluations.csv").string()), 2);
  EXPECT_NE(err_.find("is the run's evaluations file"), std::string::npos) << err_;
  EXPECT_EQ(test::slurp(dir_ / "evaluations.csv"), kRun);
}

TEST_F(PhylogenyCommandTest, RefusesWithFileLineAndColumnAndWritesNothing) {
  EXPECT_EQ(run((dir_ / "nowhere").string()), 1);
  EXPECT_EQ(err_, "swarm_report: " + (dir_ / "nowhere").string() + ": no such run folder\n");
  EXPECT_EQ(run(dir_.string()), 1);
  EXPECT_NE(err_.find("evaluations.csv: no such file (nor .zst): the run wrote no evaluations"), std::string::npos)
      << err_;
  write("evaluations.csv", "robot_id,tick,tau,fitness,is_child,genome_id,parent_a\n");
  EXPECT_EQ(run(dir_.string()), 1);
  EXPECT_NE(err_.find((dir_ / "evaluations.csv").string() + ":1: not an evaluations file: no column 'parent_b'"),
            std::string::npos)
      << err_;
  write("evaluations.csv", std::string(kHeader) + "0,400,300,1,5,1,4,1,2,1,1,1\n0,500,30-0,1,5,1,5,1,2,1,1,1\n" +
                               "0,900,300,1,5,1,6,1,2,1,1,1\n");
  EXPECT_EQ(run(dir_.string()), 1);
  EXPECT_NE(err_.find((dir_ / "evaluations.csv").string() +
                      ":3: not an evaluation row: column 'tau': '30-0' is not a whole number"),
            std::string::npos)
      << err_;
  EXPECT_FALSE(fs::exists(dir_ / "phylogeny.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "phylogeny.csv.tmp"));
  // An output folder that does not exist.
  write("evaluations.csv", kRun);
  EXPECT_EQ(run(dir_.string(), (dir_ / "no" / "p.csv").string()), 1);
  EXPECT_NE(err_.find("p.csv.tmp: cannot create"), std::string::npos) << err_;
}

}  // namespace
}  // namespace swarm::report
