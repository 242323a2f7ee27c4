#include "util/output_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "util/line_reader.h"
#include "tests/slurp.h"

namespace swarm {
namespace {
namespace fs = std::filesystem;

using test::slurp;

void spit(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

// Every line of `path` (plain or .zst), each with its '\n'; the reader's
// error, if any, after the lines.
std::string read_back(const fs::path& path) {
  util::LineReader r;
  if (auto e = r.open(path.string()); !e.empty()) return "open error: " + e;
  std::string all, line;
  while (r.next(&line)) all += line + "\n";
  if (!r.error().empty()) all += "read error: " + r.error();
  return all;
}

// `n` rows of varied content, so compression has work to do.
std::string rows(int from, int n) {
  std::string s;
  for (int i = from; i < from + n; ++i) {
    s += std::to_string(i) + "," + std::to_string(i * 7919 % 1000) + ",0.1234567890123" +
         std::to_string(i % 13) + "\n";
  }
  return s;
}

class OutputFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("swarm_output_file_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    base_ = (dir_ / "rows.csv").string();
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::string base_;
};

TEST_F(OutputFileTest, ZstdFileReadsBackAsThePlainOne) {
  for (auto c : {util::Compression::kNone, util::Compression::kZstd}) {
    util::OutputFile f;
    ASSERT_EQ(f.open((dir_ / compression_name(c)).string() + ".csv", c, false, 0), "");
    f.write(rows(0, 50000));  // several chunks and zstd blocks
    f.flush();
    f.write(rows(50000, 10));
  }
  const std::string plain = slurp(dir_ / "none.csv");
  EXPECT_EQ(plain, rows(0, 50010));
  EXPECT_LT(fs::file_size(dir_ / "zstd.csv.zst") * 3, plain.size());
  EXPECT_EQ(read_back(dir_ / "zstd.csv"), plain);
  EXPECT_EQ(read_back(dir_ / "none.csv"), plain);
}

// Resume truncates to the offset a flush returned (a frame boundary) and
// appends frames: the rows after that flush vanish, as in a plain file.
TEST_F(OutputFileTest, ZstdResumeTruncatesToTheFrameBoundaryOfTheCheckpoint) {
  uint64_t at = 0;
  {
    util::OutputFile f;
    ASSERT_EQ(f.open(base_, util::Compression::kZstd, false, 0), "");
    f.write(rows(0, 1000));
    at = f.flush();
    f.write(rows(5000, 1000));  // after the checkpoint: lost on resume
  }
  EXPECT_GT(fs::file_size(base_ + ".zst"), at);
  util::OutputFile f;
  ASSERT_EQ(f.open(base_, util::Compression::kZstd, true, at), "");
  f.write(rows(1000, 1000));
  f.close();
  EXPECT_EQ(read_back(base_), rows(0, 2000));
}

TEST_F(OutputFileTest, FlushWithoutNewRowsWritesNoEmptyFrame) {
  util::OutputFile f;
  ASSERT_EQ(f.open(base_, util::Compression::kZstd, false, 0), "");
  f.write(rows(0, 10));
  const uint64_t a = f.flush();
  EXPECT_EQ(f.flush(), a);
}

TEST_F(OutputFileTest, FreshFileRemovesTheOtherSpelling) {
  spit(base_, "stale plain rows\n");
  util::OutputFile f;
  ASSERT_EQ(f.open(base_, util::Compression::kZstd, false, 0), "");
  f.close();
  EXPECT_FALSE(fs::exists(base_));
  EXPECT_TRUE(fs::exists(base_ + ".zst"));
}

TEST_F(OutputFileTest, ResumeOfAMissingFileNamesIt) {
  util::OutputFile f;
  const auto err = f.open(base_, util::Compression::kZstd, true, 10);
  EXPECT_NE(err.find(base_ + ".zst: cannot resume"), std::string::npos) << err;
}

TEST(CompressionTest, NamesRoundTrip) {
  for (auto c : {util::Compression::kNone, util::Compression::kZstd}) {
    util::Compression back;
    ASSERT_TRUE(util::parse_compression(compression_name(c), &back));
    EXPECT_EQ(back, c);
  }
  util::Compression c;
  EXPECT_FALSE(util::parse_compression("gzip", &c));
}

// ------------------------------------------------------------ util::LineReader

TEST_F(OutputFileTest, ReaderGivesAnUnterminatedLastLineAsSuch) {
  spit(base_, "a,b\n1,2\n3,");
  util::LineReader r;
  ASSERT_EQ(r.open(base_), "");
  EXPECT_EQ(r.path(), base_);
  std::string line;
  bool terminated = false;
  ASSERT_TRUE(r.next(&line, &terminated));
  EXPECT_EQ(line, "a,b");
  EXPECT_TRUE(terminated);
  ASSERT_TRUE(r.next(&line, &terminated));
  ASSERT_TRUE(r.next(&line, &terminated));
  EXPECT_EQ(line, "3,");
  EXPECT_FALSE(terminated);
  EXPECT_FALSE(r.next(&line, &terminated));
  EXPECT_EQ(r.error(), "");
}

TEST_F(OutputFileTest, ReaderRefusesMissingAndAmbiguousFiles) {
  util::LineReader r;
  EXPECT_EQ(r.open(base_), base_ + ": no such file (nor " + base_ + ".zst)");
  spit(base_, "x\n");
  spit(base_ + ".zst", "");
  EXPECT_NE(r.open(base_).find("both exist"), std::string::npos);
}

TEST_F(OutputFileTest, ReaderReadsAnEmptyZstdFileAsEmpty) {
  spit(base_ + ".zst", "");
  EXPECT_EQ(read_back(base_), "");
}

// A run killed between checkpoints leaves an unfinished frame; a cut file
// must be an error naming the file, at every cut, never a hang or crash.
TEST_F(OutputFileTest, ReaderNamesTheFileOfATruncatedZstdFrame) {
  {
    util::OutputFile f;
    ASSERT_EQ(f.open(base_, util::Compression::kZstd, false, 0), "");
    f.write(rows(0, 3000));
  }
  const std::string whole = slurp(base_ + ".zst");
  for (size_t cut : {size_t{1}, size_t{5}, whole.size() / 2, whole.size() - 1}) {
    spit(base_ + ".zst", whole.substr(0, cut));
    const std::string got = read_back(base_);
    EXPECT_NE(got.find("read error: " + base_ + ".zst: ends inside a zstd frame"),
              std::string::npos)
        << "cut at " << cut << ": " << got.substr(got.size() > 200 ? got.size() - 200 : 0);
  }
}

TEST_F(OutputFileTest, ReaderNamesTheFileOfGarbage) {
  spit(base_ + ".zst", "tick,fitness\n1,2\nthis is not zstd at all\n");
  const std::string got = read_back(base_);
  EXPECT_NE(got.find("read error: " + base_ + ".zst: not a valid zstd file"), std::string::npos)
      << got;
  // A damaged byte inside a frame: the checksum or the decoder catches it.
  {
    util::OutputFile f;
    ASSERT_EQ(f.open(base_, util::Compression::kZstd, false, 0), "");
    f.write(rows(0, 3000));
  }
  std::string bytes = slurp(base_ + ".zst");
  bytes[bytes.size() / 2] ^= 0x55;
  spit(base_ + ".zst", bytes);
  EXPECT_NE(read_back(base_).find("read error: " + base_ + ".zst: not a valid zstd file"),
            std::string::npos);
}

}  // namespace
}  // namespace swarm
