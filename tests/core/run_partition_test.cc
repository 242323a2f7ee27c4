#include "core/run_partition.h"

#include <gtest/gtest.h>

namespace swarm {
namespace {

using V = std::vector<std::string>;

// A run's name goes into partition names, where '*', '?', '[' and '.'
// are patterns and separators: only plain names are taken.
TEST(RunPartitionTest, ARunNameIsPlainAndShort) {
  EXPECT_EQ(run_name_problem(""), "");
  EXPECT_EQ(run_name_problem("run-1f3a_B"), "");
  EXPECT_EQ(run_name_problem(std::string(64, 'a')), "");
  EXPECT_EQ(run_name_problem(std::string(65, 'a')), "is longer than 64 characters");
  for (const char* bad : {"a*", "a?", "a.b", "[ab]", "a b", "a/b", "\xc3\xa9"}) {
    EXPECT_EQ(run_name_problem(bad), "may hold only letters, digits, '_' and '-'") << bad;
  }
}

// Without a run, the names a swarm has always used; with one, its own.
TEST(RunPartitionTest, ARunPrefixesEveryPartitionAndNoRunKeepsTheDefault) {
  EXPECT_EQ(in_run("", "robot.3"), "robot.3");
  EXPECT_EQ(in_run("r7", "robot.3"), "r7.robot.3");
  EXPECT_EQ(in_run("r7", V{"robot.0", "group.1"}), (V{"r7.robot.0", "r7.group.1"}));
  EXPECT_EQ(body_partitions(""), V{});
  EXPECT_EQ(body_partitions("r7"), V{"r7"});
}

// A watcher without --run sees every run on the domain; with one, that run.
TEST(RunPartitionTest, AWatcherWithoutARunReadsEveryRun) {
  EXPECT_EQ(watched_partitions("", V{"robot.*"}), (V{"robot.*", "*.robot.*"}));
  EXPECT_EQ(watched_partitions("r7", V{"robot.*"}), V{"r7.robot.*"});
  EXPECT_EQ(watched_body_partitions(""), V{"*"});
  EXPECT_EQ(watched_body_partitions("r7"), V{"r7"});
}

}  // namespace
}  // namespace swarm
