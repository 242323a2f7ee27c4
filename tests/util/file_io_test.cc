#include "util/file_io.h"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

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
  ASSERT_EQ(util::write_file_atomically(dir_.string(), "s.json", "{\"a\": 1}"), "");
  ASSERT_EQ(util::write_file_atomically(dir_.string(), "s.json", "{}"), "");
  std::string back;
  ASSERT_TRUE(util::read_file((dir_ / "s.json").string(), &back));
  EXPECT_EQ(back, "{}");
  EXPECT_FALSE(fs::exists(dir_ / "s.json.tmp"));
}

TEST_F(FileIoTest, FailuresNameThePath) {
  const std::string why = util::write_file_atomically((dir_ / "no" / "such").string(), "x", "y");
  EXPECT_NE(why.find("no/such/x.tmp"), std::string::npos) << why;
  std::string back;
  EXPECT_FALSE(util::read_file((dir_ / "absent").string(), &back));
}

// Only regular files within their bound are inputs: a device is read
// forever, a FIFO with no writer blocks (issue 33).
TEST_F(FileIoTest, AnInputIsARegularFileWithinItsBound) {
  std::string back;
  ASSERT_EQ(util::write_file_atomically(dir_.string(), "c.xml", "<x/>"), "");
  EXPECT_EQ(util::read_input_file((dir_ / "c.xml").string(), 4, "a thing", &back), "");
  EXPECT_EQ(back, "<x/>");
  EXPECT_EQ(util::read_input_file((dir_ / "c.xml").string(), 3, "a thing", &back),
            "is 4 bytes; a thing may hold at most 3");
  EXPECT_EQ(util::input_file_problem("/dev/zero", 100, "a thing"), "is not a regular file (a device, pipe or socket?)");
  EXPECT_FALSE(util::read_file("/dev/zero", &back));
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  EXPECT_EQ(util::input_file_problem((dir_ / "fifo").string(), 100, "a thing"),
            "is not a regular file (a device, pipe or socket?)");
  EXPECT_EQ(util::input_file_problem(dir_.string(), 100, "a thing"), "is a folder, not a thing");
  EXPECT_EQ(util::input_file_problem((dir_ / "absent").string(), 100, "a thing"), "no such file");
}

// A checked file reads back whole; every single flipped bit, a cut, or a
// file without the header is refused, naming the path.
TEST_F(FileIoTest, CheckedFilesTellDamageFromAGoodFile) {
  std::string payload(300, '\0');
  for (size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<char>(i * 37);
  ASSERT_EQ(util::write_checked_file_atomically(dir_.string(), "c.pb", payload), "");
  const std::string path = (dir_ / "c.pb").string();
  std::string back;
  ASSERT_EQ(util::read_checked_file(path, &back), "");
  EXPECT_EQ(back, payload);
  std::string good;
  ASSERT_TRUE(util::read_file(path, &good));
  int refused = 0;
  for (size_t byte = 0; byte < good.size(); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      std::string bad = good;
      bad[byte] = static_cast<char>(bad[byte] ^ (1 << bit));
      std::ofstream(path, std::ios::binary | std::ios::trunc) << bad;
      std::string out;
      const std::string why = util::read_checked_file(path, &out);
      refused += !why.empty() && why.find(path) != std::string::npos;
    }
  }
  EXPECT_EQ(refused, static_cast<int>(good.size() * 8));
  std::ofstream(path, std::ios::binary | std::ios::trunc) << good.substr(0, good.size() - 1);
  EXPECT_NE(util::read_checked_file(path, &back).find("does not match"), std::string::npos);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << payload;
  EXPECT_NE(util::read_checked_file(path, &back).find("no checksum"), std::string::npos);
  EXPECT_NE(util::read_checked_file((dir_ / "absent").string(), &back).find("cannot read"), std::string::npos);
}

}  // namespace
}  // namespace swarm
