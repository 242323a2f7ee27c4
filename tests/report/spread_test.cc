#include "report/spread.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace swarm::report {
namespace {

const char* kHeader =
    "robot_id,tick,tau,fitness,plants,is_child,genome_id,parent_a,parent_b,genome_fitness,"
    "genome_evaluations,cache_fill\n";

std::string spread_of(const std::string& text, uint32_t robots, uint64_t every, std::vector<SpreadFounder>* out) {
  std::istringstream in(text);
  return genome_spread([&](std::string& l) { return static_cast<bool>(std::getline(in, l)); }, "ev.csv", robots,
                       every, out);
}

std::string child(uint32_t robot, uint64_t tick, uint64_t id, uint64_t a, uint64_t b) {
  return std::to_string(robot) + "," + std::to_string(tick) + ",100,1,1,1," + std::to_string(id) + "," +
         std::to_string(a) + "," + std::to_string(b) + ",1,1,3\n";
}

// 4 robots. Founder 10 (robot 0, tick 100); its child on robot 1 (tick
// 300, 2 of 4 = 50%), a grandchild on robot 2 through a crossover with an
// unrelated genome (tick 700: 3 of 4 = 75% < 90%), then robot 3 (tick 900:
// 90%). The second founder (tick 1000, every 1000) has no descendants.
TEST(GenomeSpreadTest, FollowsDescendantsAcrossRobots) {
  const std::string csv = std::string(kHeader) + child(0, 100, 10, 1, 2) + child(1, 300, 11, 10, 5) +
                          child(3, 500, 12, 5, 6) +     // unrelated
                          "2,600,100,1,1,0,12,5,6,1,2,3\n"  // a re-evaluation: skipped
                          + child(2, 700, 13, 12, 11) + child(0, 800, 14, 10, 10) +  // robot 0 again: no news
                          child(3, 900, 15, 13, 12) + child(1, 1000, 16, 5, 5);
  std::vector<SpreadFounder> f;
  ASSERT_EQ(spread_of(csv, 4, 1000, &f), "");
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].genome_id, 10u);
  EXPECT_EQ(f[0].reached, 4u);
  EXPECT_EQ(f[0].to_half, 200u);
  EXPECT_EQ(f[0].to_90, 800u);
  EXPECT_EQ(f[1].genome_id, 16u);
  EXPECT_EQ(f[1].reached, 1u);
  EXPECT_EQ(f[1].to_half, SpreadFounder::kNever);
  const std::string table = spread_table(f, 1000);
  EXPECT_NE(table.find("| 0.00M-0.00M | 1 | 1.00 | 200, 200 | 1.00 | 800, 800 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| 1 | 0.00 | - | 0.00 | - |"), std::string::npos) << table;
}

// With no robot count given, the file's largest id + 1; 65 founders (more
// than one word of founder bits), each its own lineage on its robot only.
TEST(GenomeSpreadTest, ManyFoundersAndTheRobotCountFromTheFile) {
  std::string csv = kHeader;
  for (uint64_t i = 0; i < 65; ++i) csv += child(static_cast<uint32_t>(i % 5), 10 * i, 100 + i, 1, 1);
  csv += child(4, 700, 999, 164, 164);  // the 65th founder's child, on its own robot
  csv += child(0, 710, 1000, 164, 999);  // ... and on robot 0: 2 of 5
  std::vector<SpreadFounder> f;
  ASSERT_EQ(spread_of(csv, 0, 10, &f), "");
  ASSERT_EQ(f.size(), 65u + 2);  // every row at a new multiple of 10 is a founder
  EXPECT_EQ(f[64].genome_id, 164u);
  EXPECT_EQ(f[64].reached, 2u);
  EXPECT_EQ(f[64].to_half, SpreadFounder::kNever);  // 2 of 5 < 3
}

TEST(GenomeSpreadTest, BadInputIsNamedByFileAndLine) {
  std::vector<SpreadFounder> f;
  EXPECT_EQ(spread_of("", 4, 10, &f), "ev.csv: empty (no header)");
  EXPECT_EQ(spread_of("tick,tau\n", 4, 10, &f).substr(0, 30), "ev.csv:1: not an evaluations f");
  EXPECT_EQ(spread_of(std::string(kHeader) + "x,1\n" + child(0, 1, 2, 3, 4), 4, 10, &f),
            "ev.csv:2: not an evaluation row");
  EXPECT_EQ(spread_of(std::string(kHeader) + child(0, 1, 2, 3, 4) + "0,5,", 4, 10, &f), "");  // cut last row
  EXPECT_EQ(f.size(), 1u);
  EXPECT_EQ(spread_of(kHeader, 4, 0, &f), "ev.csv: the founders' spacing must be > 0 ticks");
}

}  // namespace
}  // namespace swarm::report
