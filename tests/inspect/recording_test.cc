#include "inspect/recording.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace swarm::inspect {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (name + std::to_string(getpid()))).string();
}

TEST(RecordingTest, SamplesRoundTripInOrder) {
  const std::string path = temp_path("rec-ok");
  RecordWriter w;
  ASSERT_EQ(w.open(path, 7, 123, {"swarm_status", "swarm_report"}), "");
  ASSERT_EQ(w.write("swarm_status", 1, 2, std::string("\0\1\2", 3)), "");
  ASSERT_EQ(w.write("swarm_report", 3, 4, "abc"), "");
  ASSERT_EQ(w.flush(), "");
  EXPECT_EQ(w.samples(), 2u);
  RecordReader r;
  ASSERT_EQ(r.open(path), "");
  EXPECT_EQ(r.header().domain(), 7u);
  EXPECT_EQ(r.header().topics_size(), 2);
  proto::RecordedSample s;
  std::string why;
  ASSERT_TRUE(r.next(&s, &why));
  EXPECT_EQ(s.topic(), "swarm_status");
  EXPECT_EQ(s.cdr(), std::string("\0\1\2", 3));
  ASSERT_TRUE(r.next(&s, &why));
  EXPECT_EQ(s.received_ns(), 4);
  EXPECT_FALSE(r.next(&s, &why));
  EXPECT_EQ(why, "");  // a clean end
  std::filesystem::remove(path);
}

TEST(RecordingTest, ACutFileReadsUpToItsLastWholeRecord) {
  const std::string path = temp_path("rec-cut");
  {
    RecordWriter w;
    ASSERT_EQ(w.open(path, 0, 0, {"swarm_frame"}), "");
    ASSERT_EQ(w.write("swarm_frame", 1, 1, std::string(100, 'x')), "");
    ASSERT_EQ(w.write("swarm_frame", 2, 2, std::string(100, 'y')), "");
    ASSERT_EQ(w.flush(), "");
  }
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 10);
  RecordReader r;
  ASSERT_EQ(r.open(path), "");
  proto::RecordedSample s;
  std::string why;
  ASSERT_TRUE(r.next(&s, &why));
  EXPECT_FALSE(r.next(&s, &why));
  EXPECT_NE(why.find("sample 2: broken off"), std::string::npos) << why;
  std::filesystem::remove(path);
}

TEST(RecordingTest, OtherFilesAreRefusedWithTheirName) {
  const std::string path = temp_path("rec-bad");
  std::ofstream(path) << "hello, not a recording";
  RecordReader r;
  EXPECT_NE(r.open(path).find(path + ": not a swarm_inspect recording"), std::string::npos);
  RecordReader missing;
  EXPECT_NE(missing.open(path + ".none").find(": no such file"), std::string::npos);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace swarm::inspect
