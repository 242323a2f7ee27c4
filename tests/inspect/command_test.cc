#include "inspect/command.h"

#include <gtest/gtest.h>

namespace swarm::inspect {
namespace {

const std::vector<std::string> kTopics = {"swarm_frame", "swarm_status", "swarm_report", "swarm_gossip",
                                          "swarm_lockstep", "swarm_robot_stats"};

// parse_inspect_options on a command line (without the program's name).
std::string parse(std::vector<const char*> args, InspectOptions* o) {
  args.insert(args.begin(), "swarm_inspect");
  util::Flags flags({"seconds", "robot", "field", "count", "topic", "rate", "wait-readers", "duty", "receivers",
               "gossip-groups", "dot", "png"},
              {"json", "csv", "genes"});
  if (auto err = flags.parse(static_cast<int>(args.size()), args.data()); !err.empty()) return err;
  return parse_inspect_options(flags, kTopics, o);
}

TEST(CommandTest, EachBadCommandLineSaysWhatIsWrong) {
  const std::vector<std::pair<std::vector<const char*>, std::string>> cases = {
      {{}, "no command (see --help)"},
      {{"peek"}, "unknown command 'peek'"},
      {{"echo"}, "echo takes one topic"},
      {{"echo", "swarm_motors"}, "unknown topic 'swarm_motors'; the swarm's topics: swarm_frame"},
      {{"replay"}, "replay takes one file"},
      {{"ls", "extra"}, "ls takes no argument ('extra')"},
      {{"hz", "--seconds", "0"}, "--seconds takes a positive number"},
      {{"hz", "--seconds", "soon"}, "--seconds takes a positive number"},
      {{"echo", "swarm_report", "--robot", "-1"}, "--robot takes a robot id"},
      {{"gossip", "--gossip-groups", "0"}, "--gossip-groups takes a number of groups >= 1"},
      {{"echo", "swarm_report", "--count", "0"}, "--count takes a whole number >= 1"},
      {{"hz", "--topic", "swarm_frame,nope"}, "unknown topic 'nope'"},
      {{"hz", "--duty", "1.5"}, "--duty takes a share of the time in (0, 1]"},
      {{"replay", "f", "--rate", "-2"}, "--rate takes a number >= 0"},
      {{"robots", "--json", "--csv"}, "--json or --csv, not both"},
  };
  for (const auto& [args, want] : cases) {
    InspectOptions o;
    const std::string why = parse(args, &o);
    EXPECT_EQ(why.substr(0, want.size()), want) << "got: " << why;
  }
}

TEST(CommandTest, GoodOptionsAreReadAndDefaultsFollowTheSwarm) {
  InspectOptions o;
  ASSERT_EQ(parse({"echo", "swarm_report", "--field", "robot,,tick", "--count", "5", "--csv"}, &o), "");
  EXPECT_EQ(o.command, "echo");
  EXPECT_EQ(o.topic, "swarm_report");
  EXPECT_EQ(o.fields, (std::vector<std::string>{"robot", "tick"}));
  EXPECT_EQ(o.count, 5u);
  EXPECT_TRUE(o.csv);
  EXPECT_EQ(o.gossip_groups, kDefaultCacheSize);
  EXPECT_EQ(topics_for(o, kTopics), (std::vector<std::string>{"swarm_report"}));
}

TEST(CommandTest, EachCommandReadsOnlyTheTopicsItShows) {
  const auto topics_of = [](std::vector<const char*> args) {
    InspectOptions o;
    EXPECT_EQ(parse(args, &o), "");
    return topics_for(o, kTopics);
  };
  EXPECT_TRUE(topics_of({"ls"}).empty());
  EXPECT_EQ(topics_of({"hz"}), kTopics);
  EXPECT_EQ(topics_of({"bw", "--topic", "swarm_frame"}), (std::vector<std::string>{"swarm_frame"}));
  EXPECT_EQ(topics_of({"ticks"}), (std::vector<std::string>{"swarm_lockstep"}));
  EXPECT_EQ(topics_of({"gossip"}).back(), "swarm_gossip");
  EXPECT_TRUE(busy_topic("swarm_frame"));
  EXPECT_FALSE(busy_topic("swarm_report"));
}

TEST(CommandTest, ReplayKeepsTheRecordedPaceScaledByItsRate) {
  // A sample received 2 s after the first, 0.5 s into the replay.
  EXPECT_DOUBLE_EQ(replay_wait(1'000'000'000, 3'000'000'000, 1.0, 0.5), 1.5);
  EXPECT_DOUBLE_EQ(replay_wait(1'000'000'000, 3'000'000'000, 4.0, 0.25), 0.25);
  EXPECT_DOUBLE_EQ(replay_wait(1'000'000'000, 3'000'000'000, 1.0, 2.5), 0.0);  // late: no wait
  EXPECT_DOUBLE_EQ(replay_wait(1'000'000'000, 3'000'000'000, 0.0, 0.0), 0.0);  // rate 0: at once
}

TEST(CommandTest, TheViewOfACommandWithoutOneIsEmpty) {
  InspectOptions o;
  ASSERT_EQ(parse({"echo", "swarm_report"}, &o), "");
  Views views(topics_for(o, kTopics), 0);
  EXPECT_EQ(render_view(o, views, {}, {}, 1.0), "");
  ASSERT_EQ(parse({"ticks", "--json"}, &(o = InspectOptions{})), "");
  EXPECT_NE(render_view(o, views, {}, {}, 1.0), "");
}

}  // namespace
}  // namespace swarm::inspect
