// A run's view file (monitor/view_file.h): every field of every frame
// back, plain and compressed; a resumed writer truncated to its offset; and
// a file cut short, damaged, of another kind or of another format refused
// with where and why.
#include "monitor/view_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/filled_view.h"
#include "tests/slurp.h"
#include "util/file_io.h"

namespace swarm::monitor {
namespace {
namespace fs = std::filesystem;

using swarm::test::expect_same;
using swarm::test::filled_view;

class ViewFileTest : public ::testing::TestWithParam<util::Compression> {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("swarm_view_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    dir_ = dir_.string() + (GetParam() == util::Compression::kZstd ? "_zstd" : "_plain");
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  proto::ViewHeader header() const {
    proto::ViewHeader h;
    h.set_robots(5);
    h.set_every(100);
    save_shape(filled_view(true).shape, h.mutable_shape());
    return h;
  }
  // Frame k: the filled view at tick 100 k.
  static ArenaView frame(uint64_t k) {
    ArenaView v = filled_view(true);
    v.tick = 100 * k;
    v.bodies[0].x += static_cast<float>(k);
    return v;
  }
  std::string file() const {
    return (dir_ / kViewFile).string() + (GetParam() == util::Compression::kZstd ? ".zst" : "");
  }
  fs::path dir_;
};

TEST_P(ViewFileTest, EveryFieldOfEveryFrameComesBack) {
  ViewWriter w;
  ASSERT_EQ(w.open(dir_.string(), GetParam(), header(), false, 0), "");
  for (uint64_t k = 0; k < 3; ++k) w.write(frame(k));
  w.close();
  ViewReader r;
  ASSERT_EQ(r.open(dir_.string()), "");
  EXPECT_EQ(r.header().format(), kViewFormat);
  EXPECT_EQ(r.header().robots(), 5u);
  EXPECT_EQ(r.header().every(), 100u);
  ArenaView got;
  std::string why;
  for (uint64_t k = 0; k < 3; ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    ASSERT_TRUE(r.next(&got, &why)) << why;
    expect_same(got, frame(k));  // the shape from the header
  }
  EXPECT_FALSE(r.next(&got, &why));
  EXPECT_EQ(why, "");
}

TEST_P(ViewFileTest, AResumedWriterGoesOnFromItsOffsetWithNothingTwice) {
  uint64_t at = 0;
  {
    ViewWriter w;
    ASSERT_EQ(w.open(dir_.string(), GetParam(), header(), false, 0), "");
    w.write(frame(0));
    at = w.flush();
    w.write(frame(1));  // after the checkpoint: gone on resume
    w.close();
  }
  ViewWriter w;
  ASSERT_EQ(w.open(dir_.string(), GetParam(), header(), true, at), "");
  w.write(frame(2));
  w.close();
  ViewReader r;
  ASSERT_EQ(r.open(file()), "");
  ArenaView got;
  std::string why;
  ASSERT_TRUE(r.next(&got, &why)) << why;
  EXPECT_EQ(got.tick, 0u);
  ASSERT_TRUE(r.next(&got, &why)) << why;
  EXPECT_EQ(got.tick, 200u);
  EXPECT_FALSE(r.next(&got, &why));
  EXPECT_EQ(why, "");
}

TEST_P(ViewFileTest, AFileCutShortSaysWhichFrameBreaksOff) {
  ViewWriter w;
  ASSERT_EQ(w.open(dir_.string(), GetParam(), header(), false, 0), "");
  w.write(frame(0));
  w.flush();  // as at a checkpoint: frame 2 is in a zstd frame of its own
  w.write(frame(1));
  w.close();
  fs::resize_file(file(), fs::file_size(file()) - 7);
  ViewReader r;
  ASSERT_EQ(r.open(dir_.string()), "");
  ArenaView got;
  std::string why;
  ASSERT_TRUE(r.next(&got, &why)) << why;
  EXPECT_FALSE(r.next(&got, &why));
  EXPECT_NE(why.find(": frame 2: "), std::string::npos) << why;
}

INSTANTIATE_TEST_SUITE_P(PlainAndZstd, ViewFileTest,
                         ::testing::Values(util::Compression::kNone, util::Compression::kZstd));

class ViewFileRefusalTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("swarm_view_refusal_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string refusal(const std::string& bytes) {
    std::ofstream((dir_ / kViewFile).string(), std::ios::binary) << bytes;
    ViewReader r;
    return r.open(dir_.string());
  }
  fs::path dir_;
};

TEST_F(ViewFileRefusalTest, GarbageIsNotAViewFile) {
  EXPECT_NE(refusal(std::string("\xff\xff\xff\xff\xff\x0f garbage", 14)).find("not a swarm view file"),
            std::string::npos);
  EXPECT_NE(refusal("tick,season,F\n0,1,0\n").find("not a swarm view file"), std::string::npos);
}

TEST_F(ViewFileRefusalTest, AnotherFormatIsNamed) {
  proto::ViewRecord rec;
  rec.mutable_header()->set_format("swarm view 0");
  std::string bytes = rec.SerializeAsString();
  bytes.insert(bytes.begin(), static_cast<char>(bytes.size()));
  EXPECT_NE(refusal(bytes).find("format 'swarm view 0', expected 'swarm view 1'"), std::string::npos);
}

TEST_F(ViewFileRefusalTest, AMissingFileIsNamed) {
  ViewReader r;
  EXPECT_NE(r.open((dir_ / "nowhere").string()).find("no such file"), std::string::npos);
}

TEST_F(ViewFileRefusalTest, AFrameWhoseColumnsDoNotFitIsRefused) {
  ViewWriter w;
  proto::ViewHeader h;
  h.set_robots(5);
  ASSERT_EQ(w.open(dir_.string(), util::Compression::kNone, h, false, 0), "");
  ArenaView v = filled_view(true);
  v.minds.pop_back();  // two minds for three bodies
  w.write(v);
  w.close();
  ViewReader r;
  ASSERT_EQ(r.open(dir_.string()), "");
  ArenaView got;
  std::string why;
  EXPECT_FALSE(r.next(&got, &why));
  EXPECT_NE(why.find("frame 1: its columns do not fit together"), std::string::npos) << why;
}

}  // namespace
}  // namespace swarm::monitor
