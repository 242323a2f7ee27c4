#include "inspect/print.h"

#include <gtest/gtest.h>

#include <sstream>

namespace swarm::inspect {
namespace {

TEST(PrintTest, RowsBecomeAPaddedTableOrJsonLines) {
  const std::vector<Json> rows = {Json{{"topic", "swarm_frame"}, {"rate_hz", 412.3456}},
                                  Json{{"topic", "swarm_gossip_long_name"}, {"rate_hz", 2}}};
  std::ostringstream table;
  print_rows(table, rows, false);
  EXPECT_EQ(table.str(),
            "topic                   rate_hz\n"
            "swarm_frame             412\n"
            "swarm_gossip_long_name  2\n");
  std::ostringstream lines;
  print_rows(lines, rows, true);
  EXPECT_EQ(lines.str(), "{\"topic\":\"swarm_frame\",\"rate_hz\":412.3456}\n"
                         "{\"topic\":\"swarm_gossip_long_name\",\"rate_hz\":2}\n");
  std::ostringstream picked;
  print_rows(picked, rows, false, {"missing"});
  EXPECT_EQ(picked.str(), "missing\nnull\nnull\n");
}

TEST(PrintTest, EchoWritesTheCsvHeaderOnce) {
  EchoPrinter csv(EchoPrinter::Form::kCsv);
  std::ostringstream out;
  csv.print(out, "swarm_report", Json{{"robot", 1}, {"note", "a,b"}});
  csv.print(out, "swarm_report", Json{{"robot", 2}, {"note", "c"}});
  EXPECT_EQ(out.str(), "robot,note\n1,\"a,b\"\n2,c\n");

  EchoPrinter text(EchoPrinter::Form::kText);
  std::ostringstream t;
  text.print(t, "swarm_motor", Json{{"robot_id", 3}, {"wheels", {{"left", 0.5}}}});
  EXPECT_EQ(t.str(), "swarm_motor  robot_id=3  wheels.left=0.5\n");
}

TEST(PrintTest, TicksShowTheHistogramAndTheSlowest) {
  const Json t{{"ticks", 10}, {"latency_mean_us", 150.4}, {"latency_p50_us", 128}, {"latency_p90_us", 256},
               {"latency_p99_us", 512}, {"latency_max_us", 400}, {"deadlines_missed", 0}, {"robots", 5},
               {"present_min", 5}, {"present_last", 5},
               {"slowest", {Json{{"robot", 2}, {"last", 7}}}},
               {"histogram", {Json{{"from_us", 64}, {"to_us", 128}, {"ticks", 8}},
                              Json{{"from_us", 256}, {"to_us", 512}, {"ticks", 2}}}}};
  std::ostringstream out;
  print_ticks(out, t);
  const std::string s = out.str();
  EXPECT_NE(s.find("mean 150 us"), std::string::npos) << s;
  EXPECT_NE(s.find(std::string(40, '#')), std::string::npos) << s;  // the fullest bucket
  EXPECT_NE(s.find(std::string(10, '#') + "\n"), std::string::npos) << s;
  EXPECT_NE(s.find("robot 2 x7"), std::string::npos) << s;
}

}  // namespace
}  // namespace swarm::inspect
