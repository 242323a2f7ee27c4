#include "report/csv_table.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace swarm::report {
namespace {

TEST(ReportCsvTest, ReadsHeaderAndNumericRows) {
  CsvTable t;
  ASSERT_EQ(parse_csv("tick,fitness\n10,1.5\n20,-2e-3\r\n\n30,+4\n", "t.csv", &t), "");
  EXPECT_EQ(t.header, (std::vector<std::string>{"tick", "fitness"}));
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_DOUBLE_EQ(t.rows[1][1], -2e-3);
  EXPECT_DOUBLE_EQ(t.rows[2][1], 4.0);
  EXPECT_EQ(t.lines, (std::vector<int>{2, 3, 5}));
  EXPECT_EQ(t.column("fitness"), 1);
  EXPECT_EQ(t.column("nope"), -1);
}

TEST(ReportCsvTest, MalformedRowErrorNamesFileAndLine) {
  CsvTable t;
  EXPECT_EQ(parse_csv("a,b\n1,2\n3\n4,5\n", "runs/x/timeseries.csv", &t),
            "runs/x/timeseries.csv:3: expected 2 fields as in the header, found 1");
  EXPECT_EQ(parse_csv("a,b\n1,2\n3,zz\n", "f.csv", &t),
            "f.csv:3: field 2 (b) 'zz' is not a number");
  EXPECT_EQ(parse_csv("", "e.csv", &t), "e.csv:1: empty file (no header line)");
}

TEST(ReportCsvTest, UnterminatedHalfWrittenLastRowIsDropped) {
  CsvTable t;
  ASSERT_EQ(parse_csv("a,b\n1,2\n3,", "f.csv", &t), "");
  EXPECT_EQ(t.rows.size(), 1u);
  EXPECT_TRUE(t.dropped_partial_last_line);
  ASSERT_EQ(parse_csv("a,b\n1,2\n3,4", "f.csv", &t), "");  // complete, just no newline
  EXPECT_EQ(t.rows.size(), 2u);
  EXPECT_FALSE(t.dropped_partial_last_line);
}

}  // namespace
}  // namespace swarm::report
