// A replay's frames in memory: found by tick, thinned past the budget with
// every kept frame on the stride, and read from a file cut short.
#include "view/timeline.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "monitor/view_file.h"
#include "tests/view/small_arena.h"

namespace swarm::view {
namespace {

ArenaView at(uint64_t tick) {
  ArenaView v = test::small_arena();
  v.tick = tick;
  return v;
}

TEST(TimelineTest, FindsTheLastFrameAtOrBeforeATick) {
  Timeline t(1 << 20);
  for (uint64_t k = 0; k < 5; ++k) t.add(at(100 + 10 * k), {});
  EXPECT_EQ(t.index_of(0), 0u);  // before the first: the first
  EXPECT_EQ(t.index_of(100), 0u);
  EXPECT_EQ(t.index_of(129), 2u);
  EXPECT_EQ(t.index_of(130), 3u);
  EXPECT_EQ(t.index_of(1000), 4u);
  EXPECT_EQ(t.at(3, test::small_arena().shape).shape, test::small_arena().shape);
  EXPECT_TRUE(t.frame(3).shape.boxes.empty());  // held without it
}

TEST(TimelineTest, PastTheBudgetEveryOtherFrameGoesAndTheStrideHolds) {
  const size_t one = frame_bytes(at(0));
  Timeline t(one * 10);
  for (uint64_t k = 0; k < 100; ++k) t.add(at(k), {k, double(k), 0, 0});
  EXPECT_LE(t.bytes(), one * 10);
  ASSERT_GT(t.stride(), 1u);
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(t.tick(i), i * t.stride()) << "frame " << i;
    EXPECT_EQ(t.series()[i].tick, t.tick(i));
  }
  EXPECT_EQ(t.size(), (100 + t.stride() - 1) / t.stride());
}

TEST(TimelineTest, ACutFileKeepsTheFramesBeforeTheCutAndSaysWhy) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("swarm_timeline_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  proto::ViewHeader h;
  h.set_robots(2);
  h.set_every(10);
  monitor::save_shape(test::small_arena().shape, h.mutable_shape());
  monitor::ViewWriter w;
  ASSERT_EQ(w.open(dir.string(), util::Compression::kNone, h, false, 0), "");
  for (uint64_t k = 0; k < 6; ++k) w.write(at(10 * k));
  w.close();
  const fs::path file = dir / "view.pb";
  fs::resize_file(file, fs::file_size(file) - 7);  // into the last frame
  monitor::ViewReader r;
  ASSERT_EQ(r.open(file.string()), "");
  Timeline t(1 << 20);
  const std::string why = t.read(r, 100);
  EXPECT_NE(why.find("view.pb"), std::string::npos) << why;
  EXPECT_EQ(t.size(), 5u);
  EXPECT_DOUBLE_EQ(t.series()[4].fitness, 2.25);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::view
