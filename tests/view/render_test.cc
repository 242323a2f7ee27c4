// swarm_view render on a view file written here: the PNG's pixels, the
// mp4's frame count as ffprobe reads it, and the requests refused.
#include "view/render.h"

#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "monitor/view_file.h"
#include "tests/view/small_arena.h"
#include "util/file_io.h"
#include "view/canvas.h"

namespace swarm::view {
namespace {
namespace fs = std::filesystem;

class RenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("swarm_render_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // Ten frames, ticks 0 .. 900; robot 0 moves 2 units a frame.
    proto::ViewHeader h;
    h.set_robots(2);
    h.set_every(100);
    monitor::save_shape(test::small_arena().shape, h.mutable_shape());
    h.mutable_experiment()->mutable_tau()->mutable_self_adaptive()->set_min(64);
    h.mutable_experiment()->mutable_tau()->mutable_self_adaptive()->set_max(2048);
    monitor::ViewWriter w;
    ASSERT_EQ(w.open(dir_.string(), util::Compression::kZstd, h, false, 0), "");
    for (uint64_t k = 0; k < 10; ++k) w.write(frame(k));
    w.close();
  }
  void TearDown() override { fs::remove_all(dir_); }
  static ArenaView frame(uint64_t k) {
    ArenaView v = test::small_arena();
    v.tick = 100 * k;
    v.bodies[0].x = 40.0f + 2.0f * k;
    return v;
  }
  RenderDef def() const {
    RenderDef d;
    d.source = dir_.string();
    d.width = 420;
    d.height = 320;
    d.quiet = true;
    return d;
  }
  int run(const RenderDef& d) {
    out_.str("");
    err_.str("");
    return render(d, out_, err_);
  }
  fs::path dir_;
  std::ostringstream out_, err_;
};

TEST_F(RenderTest, APngOfATickHasTheRobotsColourAtItsPixelsAndThePlantsAtAPlants) {
  RenderDef d = def();
  d.png = (dir_ / "at.png").string();
  d.tick = 500;
  ASSERT_EQ(run(d), 0) << err_.str();
  EXPECT_NE(out_.str().find("tick 500"), std::string::npos) << out_.str();
  cairo_surface_t* png = cairo_image_surface_create_from_png(d.png.c_str());
  ASSERT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);
  // The same layout as the canvas that drew it.
  Canvas layout(420, 320);
  const ArenaView v = frame(5);
  layout.paint(make_scene(v, SceneDef{}, nullptr, {}));
  auto at = [&](double x, double y) {
    const Pixel p = layout.transform().to_pixel(x, y);
    const uint8_t* px = cairo_image_surface_get_data(png) + int(p.y) * cairo_image_surface_get_stride(png) + int(p.x) * 4;
    return Rgb{px[2], px[1], px[0]};
  };
  EXPECT_EQ(at(v.bodies[0].x - 2.5, v.bodies[0].y), ramp(0));  // tau 64 at x = 50 (tick 500), not 40
  EXPECT_EQ(at(180, 80), plant_colour(2));
  cairo_surface_destroy(png);
  EXPECT_FALSE(fs::exists(d.png + ".part"));
}

TEST_F(RenderTest, ATickBetweenFramesDrawsTheOneBeforeAndSaysSo) {
  RenderDef d = def();
  d.png = (dir_ / "between.png").string();
  d.tick = 450;
  ASSERT_EQ(run(d), 0) << err_.str();
  EXPECT_NE(err_.str().find("drawing tick 400"), std::string::npos) << err_.str();
}

TEST_F(RenderTest, AnMp4HoldsAFrameForEachFileFrameAtSpeedOne) {
  if (std::system("command -v ffprobe >/dev/null 2>&1") != 0) GTEST_SKIP() << "ffprobe not installed (apt-get install ffmpeg)";
  RenderDef d = def();
  d.mp4 = (dir_ / "all.mp4").string();
  d.fps = 10;
  ASSERT_EQ(run(d), 0) << err_.str();
  auto frames = [](const std::string& file) {
    const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames "
                            "-of csv=p=0 '" + file + "'";
    FILE* p = popen(cmd.c_str(), "r");
    char buf[64] = {0};
    const bool read = p && std::fgets(buf, sizeof buf, p);
    if (p) pclose(p);
    return read ? std::atoi(buf) : -1;
  };
  EXPECT_EQ(frames(d.mp4), 10);
  d.mp4 = (dir_ / "fast.mp4").string();
  d.speed = 2;
  d.from = 200;
  ASSERT_EQ(run(d), 0) << err_.str();
  EXPECT_EQ(frames(d.mp4), 4);  // file frames 200 .. 900 (8 of them), every second
  d.mp4 = (dir_ / "slow.mp4").string();
  d.speed = 0.5;
  d.from = 0;
  d.to = 200;
  ASSERT_EQ(run(d), 0) << err_.str();
  EXPECT_EQ(frames(d.mp4), 6);  // 3 frames, each twice
  EXPECT_NE(out_.str().find("6 frames"), std::string::npos) << out_.str();
}

TEST_F(RenderTest, ARangeTheFileDoesNotHoldIsRefusedAndLeavesNoFile) {
  RenderDef d = def();
  d.mp4 = (dir_ / "none.mp4").string();
  d.from = 5000;
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg not installed";
  EXPECT_EQ(run(d), 2);
  EXPECT_NE(err_.str().find("no frame of the file lies in ticks 5000"), std::string::npos) << err_.str();
  EXPECT_FALSE(fs::exists(d.mp4));
  EXPECT_FALSE(fs::exists(d.mp4 + ".part"));
}

TEST_F(RenderTest, AFileThatIsNotAViewFileIsRefusedByName) {
  const fs::path bad = dir_ / "bad";
  fs::create_directories(bad);
  ASSERT_EQ(util::write_file_atomically(bad.string(), "view.pb", "this is not a view file\n"), "");
  RenderDef d = def();
  d.source = bad.string();
  d.png = (dir_ / "bad.png").string();
  EXPECT_EQ(run(d), 1);
  EXPECT_NE(err_.str().find("view.pb"), std::string::npos) << err_.str();
  EXPECT_FALSE(fs::exists(d.png));
  d.source = (dir_ / "missing").string();
  EXPECT_EQ(run(d), 1);
  EXPECT_NE(err_.str().find("missing"), std::string::npos) << err_.str();
}

}  // namespace
}  // namespace swarm::view
