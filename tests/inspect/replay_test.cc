// swarm_inspect replay without a domain: a fake SampleSink that notes when
// (on the fake clock) each sample is written, matches a reader late or
// never, and can refuse a sample as a lagging reliable reader would.
#include "inspect/replay.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "fake_clock.h"
#include "inspect/recording.h"

namespace swarm::inspect {
namespace {

using testing::FakeClock;

const std::vector<std::string> kKnown = {"swarm_status", "swarm_report", "swarm_gossip"};
constexpr int64_t kSecond = 1'000'000'000;

struct Written {
  std::string topic, cdr;
  int64_t at_ns = 0, patience_ns = 0;
};

// What the sink saw; it outlives the sink, which replay() owns.
struct SinkLog {
  std::vector<std::string> topics;  // the sink was made for these
  std::vector<Written> writes;
  int64_t acks_waited_ns = -1;
};

class FakeSink : public SampleSink {
 public:
  FakeSink(FakeClock& clock, SinkLog& log) : clock_(clock), log_(log) {}
  uint32_t matched(const std::string& topic) const override {
    return clock_.steady_ns() >= reader_at_ns && topic == "swarm_status" ? 1 : 0;
  }
  std::string write(const std::string& topic, const std::string& cdr, int64_t patience_ns) override {
    log_.writes.push_back({topic, cdr, clock_.steady_ns(), patience_ns});
    const auto n = log_.writes.size();
    if (on_write) on_write(n);
    if (refused.count(n)) {
      clock_.advance(patience_ns);  // the reader took nothing for all that time
      return "dds_writecdr(" + topic + "): Timeout";
    }
    return "";
  }
  void wait_for_acks(int64_t timeout_ns) override { log_.acks_waited_ns = timeout_ns; }

  int64_t reader_at_ns = 0;      // a reader is matched from then on
  std::set<size_t> refused;      // these writes (1-based) fail
  std::function<void(size_t)> on_write;

 private:
  FakeClock& clock_;
  SinkLog& log_;
};

class ReplayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (std::filesystem::temp_directory_path() /
             ("replay-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
              std::to_string(getpid())))
                .string();
  }
  void TearDown() override { std::filesystem::remove(path_); }

  // A recording of statuses received at these seconds (cdr "s<i>").
  void record(const std::vector<double>& received_s, std::vector<std::string> topics = {"swarm_status"}) {
    RecordWriter w;
    ASSERT_EQ(w.open(path_, 3, 0, topics), "");
    for (size_t i = 0; i < received_s.size(); ++i) {
      const auto at = static_cast<int64_t>(received_s[i] * 1e9);
      const std::string cdr = std::string(1, 's') += std::to_string(i);  // "s" + ... trips GCC 12's -Wrestrict
      ASSERT_EQ(w.write("swarm_status", at, 5000 * kSecond + at, cdr), "");
    }
    ASSERT_EQ(w.flush(), "");
  }

  ReplayDef def(double rate, double wait_readers = 5.0) {
    ReplayDef d;
    d.file = path_;
    d.domain = 12;
    d.rate = rate;
    d.wait_readers = wait_readers;
    return d;
  }

  // Runs replay() with a FakeSink set up by `setup`.
  int run(const ReplayDef& d, const std::function<void(FakeSink&)>& setup = {}) {
    const SinkFactory make = [&](const std::vector<std::string>& topics) {
      ++sinks_made_;
      log_.topics = topics;
      auto sink = std::make_unique<FakeSink>(clock_, log_);
      if (setup) setup(*sink);
      return std::unique_ptr<SampleSink>(std::move(sink));
    };
    return replay(d, kKnown, make, clock_, stop_, err_);
  }

  std::vector<int64_t> write_times() const {
    std::vector<int64_t> t;
    for (const auto& w : log_.writes) t.push_back(w.at_ns);
    return t;
  }

  std::string path_;
  FakeClock clock_;
  std::atomic<bool> stop_{false};
  std::ostringstream err_;
  SinkLog log_;
  int sinks_made_ = 0;
};

TEST_F(ReplayTest, PacesByTheRecordedReceiveTimesTimesTheRate) {
  record({0.0, 1.0, 3.0, 3.0});
  ASSERT_EQ(run(def(2.0)), 0) << err_.str();
  EXPECT_EQ(write_times(), (std::vector<int64_t>{0, kSecond / 2, 3 * kSecond / 2, 3 * kSecond / 2}));
  ASSERT_EQ(log_.writes.size(), 4u);
  EXPECT_EQ(log_.writes[2].cdr, "s2");
  EXPECT_EQ(log_.writes[0].patience_ns, kReplayPatienceNs);
  EXPECT_EQ(log_.topics, std::vector<std::string>{"swarm_status"});
  EXPECT_EQ(log_.acks_waited_ns, 2 * kSecond);
  EXPECT_EQ(err_.str(), "swarm_inspect: replayed 4 samples from " + path_ + " onto domain 12 in 1.5 s\n");
}

// A sink that is slow to take a sample is not caught up on by sleeping
// less than nothing: the next one due goes at once.
TEST_F(ReplayTest, ASlowWriteDelaysOnlyWhatWasDueMeanwhile) {
  record({0.0, 1.0, 4.0});
  ASSERT_EQ(run(def(1.0), [&](FakeSink& s) {
              s.on_write = [&](size_t n) {
                if (n == 1) clock_.advance(2 * kSecond);
              };
            }),
            0);
  EXPECT_EQ(write_times(), (std::vector<int64_t>{0, 2 * kSecond, 4 * kSecond}));
}

TEST_F(ReplayTest, RateZeroWritesEverythingAtOnce) {
  record({0.0, 1.0, 30.0});
  ASSERT_EQ(run(def(0.0)), 0);
  EXPECT_EQ(write_times(), (std::vector<int64_t>{0, 0, 0}));
  EXPECT_EQ(clock_.sleeps, 0);
}

TEST_F(ReplayTest, WaitsForAReaderBeforeTheFirstSample) {
  record({0.0, 1.0});
  ASSERT_EQ(run(def(1.0), [](FakeSink& s) { s.reader_at_ns = 1'230'000'000; }), 0);
  ASSERT_EQ(log_.writes.size(), 2u);
  // Discovery is polled every 20 ms: the first poll after the reader came.
  EXPECT_EQ(log_.writes[0].at_ns, 1'240'000'000);
  EXPECT_EQ(log_.writes[1].at_ns, 2'240'000'000);  // paced from the first write, not from the start
}

TEST_F(ReplayTest, WithoutAReaderItWaitsOnlyWaitReadersThenReplaysAnyway) {
  record({0.0});
  ASSERT_EQ(run(def(1.0, 5.0), [](FakeSink& s) { s.reader_at_ns = 3600 * kSecond; }), 0);
  ASSERT_EQ(log_.writes.size(), 1u);
  EXPECT_EQ(log_.writes[0].at_ns, 5 * kSecond);
}

TEST_F(ReplayTest, WaitReadersZeroDoesNotWait) {
  record({0.0});
  ASSERT_EQ(run(def(1.0, 0.0), [](FakeSink& s) { s.reader_at_ns = 3600 * kSecond; }), 0);
  ASSERT_EQ(log_.writes.size(), 1u);
  EXPECT_EQ(log_.writes[0].at_ns, 0);
}

TEST_F(ReplayTest, ASampleALaggingSinkNeverTakesIsNamedNotCountedAndFails) {
  record({0.0, 0.0, 0.0});
  const int status = run(def(0.0), [](FakeSink& s) { s.refused = {2}; });
  EXPECT_EQ(status, 1);
  EXPECT_EQ(log_.writes.size(), 3u);  // the replay went on after it
  const std::string err = err_.str();
  EXPECT_NE(err.find("swarm_inspect: " + path_ + ": sample 2: dds_writecdr(swarm_status): Timeout\n"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("replayed 2 samples from " + path_ + " onto domain 12 in 30.0 s; 1 not written\n"),
            std::string::npos)
      << err;
}

TEST_F(ReplayTest, AFileThatIsNoRecordingGives2AndMakesNoSink) {
  std::ofstream(path_) << "not a recording\n";
  EXPECT_EQ(run(def(1.0)), 2);
  EXPECT_EQ(err_.str(), "swarm_inspect: " + path_ + ": not a swarm_inspect recording (no header)\n");
  EXPECT_EQ(sinks_made_, 0);
}

TEST_F(ReplayTest, AMissingFileGives2) {
  EXPECT_EQ(run(def(1.0)), 2);
  EXPECT_NE(err_.str().find(path_ + ": no such file"), std::string::npos) << err_.str();
  EXPECT_EQ(sinks_made_, 0);
}

TEST_F(ReplayTest, AFifoOrADeviceIsRefusedNotReadForever) {
  ASSERT_EQ(::mkfifo(path_.c_str(), 0600), 0);
  EXPECT_EQ(run(def(1.0)), 2);
  EXPECT_EQ(err_.str(), "swarm_inspect: " + path_ + ": is not a regular file (a device, pipe or socket?)\n");
  EXPECT_EQ(sinks_made_, 0);
}

TEST_F(ReplayTest, ATopicNotOfTheSwarmInTheHeaderGives2) {
  record({0.0}, {"swarm_status", "swarm_nope"});
  EXPECT_EQ(run(def(1.0)), 2);
  EXPECT_EQ(err_.str(), "swarm_inspect: " + path_ + ": unknown topic 'swarm_nope' in its header\n");
  EXPECT_EQ(sinks_made_, 0);
}

TEST_F(ReplayTest, AFileCutShortReplaysUpToItsLastWholeRecordAndFails) {
  record({0.0, 0.0, 0.0});
  std::filesystem::resize_file(path_, std::filesystem::file_size(path_) - 2);
  EXPECT_EQ(run(def(0.0)), 1);
  EXPECT_EQ(log_.writes.size(), 2u);
  EXPECT_NE(err_.str().find(": sample 3: broken off or corrupt (replayed the 2 before it)\n"), std::string::npos)
      << err_.str();
  EXPECT_NE(err_.str().find("replayed 2 samples"), std::string::npos);
}

TEST_F(ReplayTest, ASinkThatCannotBeMadeGives1WithItsReason) {
  record({0.0});
  const SinkFactory failing = [](const std::vector<std::string>&) -> std::unique_ptr<SampleSink> {
    throw std::runtime_error("dds_create_domain: Error");
  };
  EXPECT_EQ(replay(def(1.0), kKnown, failing, clock_, stop_, err_), 1);
  EXPECT_EQ(err_.str(), "swarm_inspect: dds_create_domain: Error\n");
}

TEST_F(ReplayTest, AStopRequestEndsTheReplay) {
  record({0.0, 1.0, 2.0, 3.0});
  ASSERT_EQ(run(def(1.0), [&](FakeSink& s) {
              s.on_write = [&](size_t n) {
                if (n == 2) stop_ = true;
              };
            }),
            0);
  EXPECT_EQ(log_.writes.size(), 2u);
  EXPECT_EQ(clock_.now_s(), 1.0);  // not paced on to the samples left out
  EXPECT_NE(err_.str().find("replayed 2 samples"), std::string::npos) << err_.str();
}

// Issue 33: a second sample 9e18 ns after the first slept for centuries.
// A pause past kMaxReplayGapNs is replayed as that long, and said once.
TEST_F(ReplayTest, APauseLongerThanAMinuteIsReplayedAsAMinuteAndSaid) {
  record({0.0, 1.0, 9e9, 9e9 + 1, 9e9 + 3601});
  ASSERT_EQ(run(def(1.0)), 0) << err_.str();
  const int64_t gap = kMaxReplayGapNs;
  const std::vector<int64_t> want{0, kSecond, kSecond + gap, 2 * kSecond + gap, 2 * kSecond + 2 * gap};
  ASSERT_EQ(write_times().size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR(static_cast<double>(write_times()[i]), static_cast<double>(want[i]), 1e3) << i;  // 9e18 ns in a double
  }
  EXPECT_NE(err_.str().find("sample 3 was received 9e+09 s after the one before; replayed 60 s after it (and any more "
                            "such)"),
            std::string::npos)
      << err_.str();
  EXPECT_NE(err_.str().find("; 2 pauses longer than 60 s shortened"), std::string::npos) << err_.str();
}

// Every wait answers a stop request within 100 ms, however long it is.
TEST_F(ReplayTest, AStopRequestEndsAWaitForTheNextSample) {
  record({0.0, 50.0});
  clock_.on_sleep = [&] {
    if (clock_.now_s() >= 2.0) stop_ = true;
  };
  ASSERT_EQ(run(def(1.0)), 0) << err_.str();
  EXPECT_EQ(log_.writes.size(), 1u);
  EXPECT_EQ(clock_.now_s(), 2.0);
}

TEST_F(ReplayTest, AStopRequestEndsTheWaitForAReader) {
  record({0.0});
  clock_.on_sleep = [&] {
    if (clock_.now_s() >= 1.0) stop_ = true;
  };
  ASSERT_EQ(run(def(1.0, 5.0), [](FakeSink& s) { s.reader_at_ns = 3600 * kSecond; }), 0);
  EXPECT_EQ(clock_.now_s(), 1.0);
  EXPECT_TRUE(log_.writes.empty());
}

}  // namespace
}  // namespace swarm::inspect
