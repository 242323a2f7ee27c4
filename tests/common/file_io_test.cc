#include "common/file_io.h"

#include <unistd.h>

#include <filesystem>

#include <gtest/gtest.h>

namespace swarm {
namespace {

namespace fs = std::filesystem;

class FileIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("file_io_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(FileIoTest, AtomicWriteReplacesWhole) {
  ASSERT_EQ(write_file_atomically(dir_.string(), "s.json", "{\"a\": 1}"), "");
  ASSERT_EQ(write_file_atomically(dir_.string(), "s.json", "{}"), "");
  std::string back;
  ASSERT_TRUE(read_file((dir_ / "s.json").string(), &back));
  EXPECT_EQ(back, "{}");
  EXPECT_FALSE(fs::exists(dir_ / "s.json.tmp"));
}

TEST_F(FileIoTest, FailuresNameThePath) {
  const std::string why = write_file_atomically((dir_ / "no" / "such").string(), "x", "y");
  EXPECT_NE(why.find("no/such/x.tmp"), std::string::npos) << why;
  std::string back;
  EXPECT_FALSE(read_file((dir_ / "absent").string(), &back));
}

}  // namespace
}  // namespace swarm
