// The page's protocol: commands read with their errors, and a frame that
// carries the scene's items, the legend and each robot's pose and colour.
#include "view/page_messages.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/view/small_arena.h"

namespace swarm::view {
namespace {

using Json = nlohmann::json;

TEST(PageMessagesTest, CommandsAreReadWithTheirNumbers) {
  Command c;
  ASSERT_EQ(parse_command(R"({"cmd":"seek","tick":4500})", &c), "");
  EXPECT_EQ(c.kind, Command::Kind::kSeek);
  EXPECT_DOUBLE_EQ(c.number, 4500);
  ASSERT_EQ(parse_command(R"({"cmd":"step","frames":-1})", &c), "");
  EXPECT_DOUBLE_EQ(c.number, -1);
  ASSERT_EQ(parse_command(R"({"cmd":"colour","by":"lineage"})", &c), "");
  EXPECT_EQ(c.colour_by, ColourBy::kLineage);
  ASSERT_EQ(parse_command(R"({"cmd":"gossip","on":false})", &c), "");
  EXPECT_FALSE(c.on);
}

TEST(PageMessagesTest, WhatIsNoCommandSaysWhy) {
  Command c;
  EXPECT_EQ(parse_command("not json", &c), "not a JSON object");
  EXPECT_EQ(parse_command("[1]", &c), "not a JSON object");
  EXPECT_EQ(parse_command(R"({"cmd":"fly"})", &c), "unknown command 'fly'");
  EXPECT_NE(parse_command(R"({"cmd":"seek"})", &c).find("tick"), std::string::npos);
  EXPECT_NE(parse_command(R"({"cmd":"seek","tick":-5})", &c).find("out of range"), std::string::npos);
  EXPECT_NE(parse_command(R"({"cmd":"colour","by":"mood"})", &c).find("tau"), std::string::npos);
}

TEST(PageMessagesTest, AFrameCarriesTheScenesItemsAndEachRobotsPoseAndColour) {
  const ArenaView v = test::small_arena();
  SceneDef sd;
  const Scene s = make_scene(v, sd, nullptr, {});
  FrameInfo info;
  info.index = 3;
  const Json j = Json::parse(frame_json(v, s, sd.scale, Show{}, info));
  EXPECT_EQ(j["kind"], "frame");
  EXPECT_EQ(j["tick"], 1000);
  EXPECT_EQ(j["index"], 3);
  EXPECT_TRUE(j["behind_ms"].is_null());
  EXPECT_EQ(j["items"].size(), s.items.size());
  EXPECT_EQ(j["legend"]["title"], s.legend.title);
  ASSERT_EQ(j["robots"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["robots"][1]["x"].get<double>(), 30);
  EXPECT_DOUBLE_EQ(j["robots"][1]["heading"].get<double>(), 1.5708);
  EXPECT_EQ(j["robots"][0]["colour"], hex(robot_colour(sd.scale, v.bodies[0], &v.minds[0])));
  // A robot's disc names it, for the page's picking.
  bool disc = false;
  for (const auto& it : j["items"]) disc = disc || (it["k"] == "disc" && it.value("robot", -1) == 1);
  EXPECT_TRUE(disc);
}

TEST(PageMessagesTest, StatusAndHelloSayWhatTheyAre) {
  const Json s = Json::parse(status_json(Status::kWaiting, "waiting for a swarm on domain 7"));
  EXPECT_EQ(s["state"], "waiting");
  Hello h;
  h.live = true;
  h.domain = 7;
  const Json j = Json::parse(hello_json(h));
  EXPECT_EQ(j["mode"], "live");
  EXPECT_EQ(j["domain"], 7);
  EXPECT_EQ(j["speeds"].front(), 0.25);
  EXPECT_EQ(j["speeds"].back(), 64);
}

}  // namespace
}  // namespace swarm::view
