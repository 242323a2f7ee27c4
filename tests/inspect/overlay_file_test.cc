// gossip --dot / --png: the overlay's files.
#include "inspect/overlay_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace swarm::inspect {
namespace {

namespace fs = std::filesystem;

class OverlayFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("overlay-" + std::to_string(getpid()));
    fs::create_directories(dir_);
    for (uint32_t id : {0u, 1u}) {
      EvaluationReport r;
      r.robot_id = id;
      r.cache_peers = {1 - id};
      views_.reports[id] = r;
    }
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }

  fs::path dir_;
  Views views_{{"swarm_report"}};
};

TEST_F(OverlayFileTest, DotWritesTheOverlayForGraphviz) {
  const fs::path dot = dir_ / "o.dot";
  EXPECT_EQ(write_overlay(views_, dot.string(), ""), "");
  EXPECT_EQ(slurp(dot), overlay_dot(views_));
  EXPECT_NE(slurp(dot).find("0 -> 1;"), std::string::npos);
}

TEST_F(OverlayFileTest, AFileThatCannotBeWrittenIsNamed) {
  const std::string why = write_overlay(views_, (dir_ / "missing" / "o.dot").string(), "");
  EXPECT_NE(why.find((dir_ / "missing").string()), std::string::npos) << why;
}

// --png alone: the .dot it renders from is a temporary, gone afterwards
// whether Graphviz ran or not.
TEST_F(OverlayFileTest, PngAloneRendersAndLeavesNoDotBehind) {
  const fs::path png = dir_ / "o.png";
  const std::string why = write_overlay(views_, "", png.string());
  EXPECT_FALSE(fs::exists(png.string() + ".dot"));
  if (why == "--png: cannot run Graphviz's dot (apt-get install graphviz)") GTEST_SKIP() << why;
  ASSERT_EQ(why, "");
  EXPECT_EQ(slurp(png).substr(0, 4), "\x89PNG");
}

}  // namespace
}  // namespace swarm::inspect
