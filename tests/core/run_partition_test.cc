#include "core/run_partition.h"

#include <gtest/gtest.h>

#include "core/messages.h"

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
  EXPECT_EQ(watched_body_partitions("r7"), (V{"r7", "r7.from.*"}));
}

// A robot speaks in a partition that names it; the receivers read every
// speaker's, and a writer's partitions say which robot it may speak for.
TEST(RunPartitionTest, ARobotSpeaksInAPartitionThatNamesIt) {
  EXPECT_EQ(speaker_partition("", 3), "from.3");
  EXPECT_EQ(speaker_partition("r7", 3), "r7.from.3");
  EXPECT_EQ(speaker_partition("r7", kAnyRobotId), "r7.from.any");
  EXPECT_EQ(replay_speaker_partition("r7"), "r7.from.replay");
  EXPECT_EQ(speakers_partitions(""), V{"from.*"});
  EXPECT_EQ(speakers_partitions("r7"), V{"r7.from.*"});
  EXPECT_EQ(robot_named(V{"r7.from.3"}), 3u);
  EXPECT_EQ(robot_named(V{"from.1023"}), 1023u);
  EXPECT_EQ(robot_named(V{"r7", "r7.from.12"}), 12u);
  EXPECT_EQ(robot_named(V{"r7.from.3", "r7.from.3"}), 3u);
  // Gossip: the sender's partition within the group's.
  EXPECT_EQ(from_robot("r7.group.2", 5), "r7.group.2.from.5");
  EXPECT_EQ(from_any_robot("r7.group.2"), "r7.group.2.from.*");
  EXPECT_EQ(robot_named(V{"r7.group.2.from.5"}), 5u);
  EXPECT_EQ(robot_named(V{"robot.3.from.0"}), 0u);
  // The last "from." is the robot whose grant ("*.from.1") allowed it.
  EXPECT_EQ(robot_named(V{"r7.from.2.from.1"}), 1u);
  // Names no robot: no partition, the default, the body's, a free id's, a
  // replay's, a word that only ends in "from".
  for (const V& none : {V{}, V{""}, V{"r7"}, V{"r7.from.any"}, V{"r7.from.replay"}, V{"robot.replay"},
                        V{"r7.xfrom.3"}}) {
    EXPECT_EQ(robot_named(none), kNamesNoRobot) << (none.empty() ? "(none)" : none[0]);
  }
  // Unclear, so believed for no robot: two robots, or a "from." followed by
  // no plain number.
  for (const V& unclear : {V{"r7.from.3", "r7.from.4"}, V{"r7.from.*"}, V{"r7.from."}, V{"r7.from.03"},
                           V{"r7.from.3x"}, V{"r7.from.1234567890"}, V{"r7.from.3", "r7.from.x"}}) {
    EXPECT_EQ(robot_named(unclear), kNamesUnclear) << unclear[0];
  }
  EXPECT_TRUE(may_speak_for(3, 3));
  EXPECT_TRUE(may_speak_for(kNamesNoRobot, 3));
  EXPECT_FALSE(may_speak_for(4, 3));
  EXPECT_FALSE(may_speak_for(kNamesUnclear, 3));
}

}  // namespace
}  // namespace swarm
