// What each page is sent: a replay's hello, status, frames as it plays,
// the tick asked for on a step or a seek, the legend of the colour chosen;
// a live swarm's waiting, live and ended, and its robots' minds.
#include "view/viewer.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/view/samples.h"
#include "tests/view/small_arena.h"
#include "view/scales.h"

namespace swarm::view {
namespace {

using Json = nlohmann::json;

std::vector<Json> of_kind(const std::vector<Outgoing>& out, const std::string& kind) {
  std::vector<Json> js;
  for (const auto& o : out) {
    Json j = Json::parse(o.text);
    if (j["kind"] == kind) js.push_back(j);
  }
  return js;
}

class ReplayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    replay_.source = "run/view.pb.zst";
    replay_.header.set_robots(2);
    replay_.header.set_every(100);
    replay_.shape = test::small_arena().shape;
    replay_.timeline = Timeline(1 << 20);
    for (uint64_t k = 0; k < 20; ++k) {
      ArenaView v = test::small_arena();
      v.tick = 100 * k;
      v.bodies[0].x = 40.0f + k;
      SeriesPoint p;
      point_of(v, &p);
      replay_.timeline.add(v, p);
    }
  }
  Replay replay_;
};

TEST_F(ReplayTest, APageGetsHelloStatusAndTheFirstFrameThenFramesAsItPlays) {
  Viewer viewer(&replay_, ColourBy::kTau, 300);
  viewer.open(1);
  auto out = viewer.step(0, 0);
  ASSERT_EQ(of_kind(out, "hello").size(), 1u);
  EXPECT_EQ(of_kind(out, "hello")[0]["frames"], 20);
  EXPECT_EQ(of_kind(out, "status")[0]["state"], "replay");
  ASSERT_EQ(of_kind(out, "frame").size(), 1u);
  EXPECT_EQ(of_kind(out, "frame")[0]["tick"], 0);
  EXPECT_EQ(of_kind(out, "series").size(), 1u);
  out = viewer.step(0.05, 0);  // half a frame at 1x: nothing new
  EXPECT_TRUE(of_kind(out, "frame").empty());
  out = viewer.step(0.3, 0);
  ASSERT_EQ(of_kind(out, "frame").size(), 1u);
  EXPECT_EQ(of_kind(out, "frame")[0]["tick"], 300);
  EXPECT_TRUE(of_kind(out, "status").empty());  // sent once
}

TEST_F(ReplayTest, StepSeekAndPauseShowTheTickAskedFor) {
  Viewer viewer(&replay_, ColourBy::kTau, 0);
  viewer.open(1);
  viewer.step(0, 0);
  ASSERT_EQ(viewer.command(1, R"({"cmd":"seek","tick":1250})"), "");
  auto f = of_kind(viewer.step(0, 0), "frame");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0]["tick"], 1200);  // the frame before
  ASSERT_EQ(viewer.command(1, R"({"cmd":"step","frames":1})"), "");
  f = of_kind(viewer.step(0, 0), "frame");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0]["tick"], 1300);
  EXPECT_EQ(f[0]["playing"], false);
  EXPECT_TRUE(of_kind(viewer.step(5, 0), "frame").empty());  // paused
  ASSERT_EQ(viewer.command(1, R"({"cmd":"step","frames":-1})"), "");
  f = of_kind(viewer.step(0, 0), "frame");
  EXPECT_EQ(f[0]["tick"], 1200);
  EXPECT_NE(viewer.command(1, R"({"cmd":"seek"})"), "");
  EXPECT_NE(viewer.command(9, R"({"cmd":"play"})"), "");  // no such page
}

TEST_F(ReplayTest, EachPageHasItsOwnColourAndPlace) {
  Viewer viewer(&replay_, ColourBy::kTau, 0);
  viewer.open(1);
  viewer.open(2);
  viewer.step(0, 0);
  viewer.command(1, R"({"cmd":"colour","by":"fitness"})");
  viewer.command(2, R"({"cmd":"seek","tick":500})");
  const auto out = viewer.step(0, 0);
  for (const auto& o : out) {
    const Json j = Json::parse(o.text);
    if (j["kind"] != "frame") continue;
    if (o.client == 1) {
      EXPECT_EQ(j["legend"]["title"].get<std::string>().find("fitness"), 0u) << j["legend"]["title"];
      EXPECT_EQ(j["tick"], 0);
    } else {
      EXPECT_EQ(j["tick"], 500);
      EXPECT_EQ(j["colour_by"], "tau");
    }
  }
  viewer.close(1);
  EXPECT_EQ(viewer.clients(), 1u);
}

TEST(ReplayFaultTest, AFileThatCouldNotBeReadIsThePagesError) {
  Replay bad;
  bad.source = "x/view.pb.zst";
  bad.fault = "x/view.pb.zst: not a swarm view file";
  Viewer viewer(&bad, ColourBy::kTau, 0);
  viewer.open(1);
  const auto s = of_kind(viewer.step(0, 0), "status");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0]["state"], "error");
  EXPECT_EQ(s[0]["text"], bad.fault);
}

using test::stats_sample;
using test::view_sample;

TEST(LiveTest, WaitingThenLiveWithMindsOnceEveryRobotSpokeThenEnded) {
  LiveArena arena(1000);
  Viewer viewer(&arena, 7, ColourBy::kTau, 0);
  viewer.open(1);
  auto s = of_kind(viewer.step(0, 0), "status");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0]["state"], "waiting");
  EXPECT_NE(s[0]["text"].get<std::string>().find("domain 7"), std::string::npos);
  const int64_t t0 = 1'000'000'000'000;
  arena.take(view_sample(500, t0), t0 + 20'000'000);
  arena.take(stats_sample(0, {.tau = 64}, 1, 10), t0);
  auto out = viewer.step(0, t0 + 30'000'000);
  EXPECT_EQ(of_kind(out, "status")[0]["state"], "live");
  EXPECT_EQ(of_kind(out, "hello")[0]["mode"], "live");
  auto f = of_kind(out, "frame");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0]["behind_ms"], 30);
  EXPECT_EQ(f[0]["robots"][0]["colour"], hex(kUnknown));  // robot 1 has not spoken: no minds
  arena.take(stats_sample(1, {.tau = 2048}, 0, 4), t0);
  arena.take(stats_sample(0, {.tau = 64}, 1, 25), t0);
  arena.take(view_sample(600, t0 + 100'000'000), t0 + 100'000'000);
  f = of_kind(viewer.step(0, t0 + 100'000'000), "frame");
  ASSERT_EQ(f.size(), 1u);
  MindInView tau64;
  tau64.tau = 64;
  EXPECT_EQ(f[0]["robots"][0]["colour"], hex(robot_colour(ColourScale{}, arena.view().bodies[0], &tau64)));
  ASSERT_EQ(arena.links().size(), 2u);
  EXPECT_EQ(arena.links()[0].messages, 15u);  // 25 - 10 in the last round
  EXPECT_TRUE(of_kind(viewer.step(0, t0 + 200'000'000), "frame").empty());  // nothing new
  s = of_kind(viewer.step(0, t0 + 100'000'000 + LiveArena::kEndedAfterNs + 1), "status");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0]["state"], "ended");
  EXPECT_NE(s[0]["text"].get<std::string>().find("tick 600"), std::string::npos);
}

TEST(LiveTest, AnOlderViewThanTheLatestIsNotShown) {
  LiveArena arena(1000);
  arena.take(view_sample(600, 0), 0);
  arena.take(view_sample(500, 0), 0);
  EXPECT_EQ(arena.view().tick, 600u);
  InspectedSample bad = view_sample(700, 0);
  bad.why = "a robot count beyond the limit";
  EXPECT_FALSE(arena.take(bad, 0));
  EXPECT_EQ(arena.view().tick, 600u);
}

}  // namespace
}  // namespace swarm::view
