#include "report/lineage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

namespace swarm::report {
namespace {

const char* kHeader =
    "robot_id,tick,tau,fitness,plants,is_child,genome_id,parent_a,parent_b,genome_fitness,"
    "genome_evaluations,cache_fill\n";

std::string tau_selection_of(const std::string& text, uint64_t bin,
                             std::vector<TauSelectionBin>* out) {
  std::istringstream in(text);
  return tau_selection([&](std::string& l) { return static_cast<bool>(std::getline(in, l)); },
                       "ev.csv", bin, out);
}

// Two initial genomes (tau 64 and 1024) are re-evaluated: the pool, of
// geometric mean sqrt(64 * 1024) = 256. Two children are made, both from the
// short one (parents' tau 64: 2 octaves below the pool); one child (tau 128)
// is accepted: it is re-evaluated later; the other (tau 512) is not.
TEST(TauSelectionTest, MeasuresTournamentAndReplacementBias) {
  const std::string csv = std::string(kHeader) +
                          "0,64,64,1,1,0,1,0,0,1,1,0\n"
                          "1,1024,1024,1,1,0,2,0,0,1,1,0\n"
                          "0,1100,128,1,1,1,3,1,1,1,1,1\n"
                          "1,1200,512,1,1,1,4,1,1,1,1,1\n"
                          "0,2500,128,1,1,0,3,1,1,1,2,1\n";  // second bin
  std::vector<TauSelectionBin> bins;
  ASSERT_EQ(tau_selection_of(csv, 2000, &bins), "");
  ASSERT_EQ(bins.size(), 2u);
  EXPECT_EQ(bins[0].pool_genomes, 2u);
  EXPECT_DOUBLE_EQ(bins[0].pool_tau, 256.0);
  EXPECT_DOUBLE_EQ(bins[0].parent_tau, 64.0);
  EXPECT_DOUBLE_EQ(bins[0].tournament_octaves, -2.0);
  EXPECT_EQ(bins[0].children, 2u);
  EXPECT_DOUBLE_EQ(bins[0].child_tau, 256.0);  // sqrt(128 * 512)
  EXPECT_EQ(bins[0].accepted, 1u);
  EXPECT_DOUBLE_EQ(bins[0].accepted_tau, 128.0);
  EXPECT_DOUBLE_EQ(bins[0].replacement_octaves, -1.0);
  EXPECT_EQ(bins[1].children, 0u);
  EXPECT_EQ(bins[1].pool_genomes, 1u);
  EXPECT_DOUBLE_EQ(bins[1].pool_tau, 128.0);
  EXPECT_NE(tau_selection_table(bins).find("-2.000"), std::string::npos);
}

TEST(TauSelectionTest, BadInputNamesFileAndLine) {
  std::vector<TauSelectionBin> bins;
  EXPECT_EQ(tau_selection_of("", 10, &bins), "ev.csv: empty (no header)");
  EXPECT_EQ(tau_selection_of("tick,season\n1,2\n", 10, &bins).rfind("ev.csv:1: not an evaluations", 0),
            0u);
  EXPECT_EQ(tau_selection_of(std::string(kHeader) + "0,64,64,1,1,0,1,0,0,1,1,0\n0,x,1\n1,2\n", 10,
                             &bins),
            "ev.csv:3: not an evaluation row");
  // A cut-off last row is a run still writing: ignored.
  EXPECT_EQ(tau_selection_of(std::string(kHeader) + "0,64,64,1,1,0,1,0,0,1,1,0\n0,70,64,1", 10, &bins),
            "");
  EXPECT_NE(tau_selection_of(kHeader, 0, &bins), "");
}

}  // namespace
}  // namespace swarm::report
