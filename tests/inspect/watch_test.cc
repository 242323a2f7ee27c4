// swarm_inspect's watch without a domain: a fake SampleSource whose poll
// moves the fake clock by its timeout (as a poll that waits for samples
// does) and hands out what the test scripts, and only of topics listened to.
#include "inspect/watch.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <sstream>

#include "fake_clock.h"
#include "inspect/recording.h"
#include "inspect/sample_json.h"

namespace swarm::inspect {
namespace {

using testing::FakeClock;

const std::vector<std::string> kSwarmTopics = {
    "swarm_frame",       "swarm_motor",    "swarm_status", "swarm_control",    "swarm_report",
    "swarm_robot_stats", "swarm_lockstep", "swarm_join",   "swarm_join_reply", "swarm_gossip"};
constexpr int64_t kSecond = 1'000'000'000;

ParticipantInfo participant(const std::string& role, bool swarm = true) {
  ParticipantInfo p;
  p.domain = 7;
  p.guid = "01:" + role;
  p.swarm = swarm;
  p.identity.role = role;
  p.identity.host = "vm";
  p.identity.pid = 42;
  return p;
}

InspectedSample report(uint32_t robot, uint64_t tick) {
  EvaluationReport r;
  r.robot_id = robot;
  r.tick = tick;
  r.cache_peers = {(robot + 1) % 3};
  InspectedSample s;
  s.topic = "swarm_report";
  s.bytes = 156;
  s.message = r;
  s.cdr = "report " + std::to_string(robot) + " " + std::to_string(tick);
  s.received_ns = static_cast<int64_t>(tick);
  return s;
}

InspectedSample of_topic(const std::string& topic, Decoded m) {
  InspectedSample s;
  s.topic = topic;
  s.bytes = 84;
  s.message = std::move(m);
  s.cdr = topic;
  return s;
}

struct Switch {
  int64_t at_ns;
  std::string topic;
  bool on;
  bool operator==(const Switch&) const = default;
};

class FakeSource : public SampleSource {
 public:
  // A watch that should have ended but goes on is stopped after
  // kMaxPolls, so that it fails its test rather than hangs it.
  static constexpr int kMaxPolls = 100'000;

  FakeSource(FakeClock& clock, const std::vector<std::string>& topics, std::atomic<bool>& stop)
      : clock_(clock), stop_(stop) {
    for (const auto& t : topics) listening[t] = true;
  }
  std::vector<ParticipantInfo> participants() override {
    return clock_.steady_ns() >= swarm_from_ns ? swarm : std::vector<ParticipantInfo>{};
  }
  std::vector<EndpointInfo> endpoints() override { return {}; }
  bool listen(const std::string& topic, bool on) override {
    if (!listening.count(topic)) return false;
    listening[topic] = on;
    switches.push_back({clock_.steady_ns(), topic, on});
    return true;
  }
  int poll(int64_t timeout_ns, const std::function<void(const InspectedSample&)>& f) override {
    if (++polls >= kMaxPolls) stop_ = true;
    timeouts.push_back(timeout_ns);
    clock_.advance(timeout_ns);
    int n = 0;
    if (!produce) return 0;
    for (const auto& s : produce(polls)) {
      if (!listening.at(s.topic)) continue;  // no reader: the swarm sent it nothing
      f(s);
      ++n;
    }
    return n;
  }

  std::vector<ParticipantInfo> swarm;  // discovered from `swarm_from_ns` on
  int64_t swarm_from_ns = 0;
  std::function<std::vector<InspectedSample>(int poll)> produce;  // poll: 1, 2, ...
  std::map<std::string, bool> listening;
  std::vector<Switch> switches;
  std::vector<int64_t> timeouts;
  int polls = 0;

 private:
  FakeClock& clock_;
  std::atomic<bool>& stop_;
};

class WatchTest : public ::testing::Test {
 protected:
  void TearDown() override {
    if (!path_.empty()) std::filesystem::remove(path_);
  }

  // The watch of a command line (without the program's name), as the
  // program parses it; the source reads the command's topics and sees a
  // world from the start unless the test says otherwise.
  void command(std::vector<const char*> args) {
    args.insert(args.begin(), "swarm_inspect");
    util::Flags flags({"seconds", "robot", "field", "count", "topic", "duty", "dot", "png"}, {"json", "csv"});
    ASSERT_EQ(flags.parse(static_cast<int>(args.size()), args.data()), "");
    ASSERT_EQ(parse_inspect_options(flags, kSwarmTopics, &def_.options), "");
    def_.domain = 7;
    def_.topics = topics_for(def_.options, kSwarmTopics);
    source_ = std::make_unique<FakeSource>(clock_, def_.topics, stop_);
    source_->swarm = {participant("world")};
  }
  int run() { return watch(def_, *source_, clock_, stop_, out_, err_); }

  std::string temp_path(const std::string& name) {
    path_ = (std::filesystem::temp_directory_path() / (name + std::to_string(getpid()))).string();
    return path_;
  }
  std::vector<Json> out_lines() const {
    std::vector<Json> rows;
    std::istringstream in(out_.str());
    for (std::string line; std::getline(in, line);) rows.push_back(Json::parse(line));
    return rows;
  }

  FakeClock clock_;
  std::atomic<bool> stop_{false};
  std::ostringstream out_, err_;
  WatchDef def_;
  std::unique_ptr<FakeSource> source_;
  std::string path_;
};

TEST_F(WatchTest, NoSwarmSeenSaysSoAfterTenSecondsOfItsClock) {
  command({"ls"});
  // Neither another DDS application nor another inspector is a swarm.
  source_->swarm = {participant("ros", /*swarm=*/false), participant("inspect")};
  EXPECT_EQ(run(), 1);
  EXPECT_EQ(err_.str(), "swarm_inspect: no swarm on domain 7 (no participant of the swarm after 10 s)\n");
  EXPECT_EQ(clock_.steady_ns(), 10 * kSecond);
  EXPECT_EQ(out_.str(), "");
}

TEST_F(WatchTest, NoSwarmSeenWithinSecondsGivesUpAtSeconds) {
  command({"robots", "--seconds", "3"});
  source_->swarm_from_ns = 3600 * kSecond;
  EXPECT_EQ(run(), 1);
  EXPECT_EQ(err_.str(), "swarm_inspect: no swarm on domain 7 (no participant of the swarm after 3 s)\n");
  EXPECT_EQ(clock_.steady_ns(), 3 * kSecond);
}

TEST_F(WatchTest, ASwarmSeenLateButWithinTheWatchIsShownAtItsEnd) {
  command({"ls", "--seconds", "5", "--json"});
  source_->swarm_from_ns = 4 * kSecond;
  EXPECT_EQ(run(), 0) << err_.str();
  EXPECT_EQ(clock_.steady_ns(), 5 * kSecond);
  const auto rows = out_lines();
  ASSERT_EQ(rows.size(), 1u);  // printed once, at the end
  EXPECT_EQ(rows[0]["kind"], "participant");
  EXPECT_EQ(rows[0]["role"], "world");
}

// A sample of the swarm's topics is a swarm, whoever discovery shows.
TEST_F(WatchTest, ASampleIsASwarmEvenBeforeDiscoveryShowsOne) {
  command({"echo", "swarm_report", "--count", "1"});
  source_->swarm_from_ns = 3600 * kSecond;
  source_->produce = [](int) { return std::vector<InspectedSample>{report(0, 1)}; };
  EXPECT_EQ(run(), 0) << err_.str();
  EXPECT_EQ(source_->polls, 1);
}

TEST_F(WatchTest, EchoCountStopsAfterNSamples) {
  command({"echo", "swarm_report", "--count", "3", "--field", "robot,tick", "--csv"});
  source_->produce = [](int poll) {
    return std::vector<InspectedSample>{report(2 * poll, 10 * poll), report(2 * poll + 1, 10 * poll)};
  };
  EXPECT_EQ(run(), 0) << err_.str();
  EXPECT_EQ(out_.str(), "robot,tick\n2,10\n3,10\n4,20\n");
  EXPECT_EQ(source_->polls, 2);  // not one poll more
}

TEST_F(WatchTest, EchoRobotShowsOnlySamplesAboutThatRobot) {
  command({"echo", "swarm_report", "--robot", "1", "--count", "2", "--json", "--field", "robot,tick"});
  source_->produce = [](int poll) {
    return std::vector<InspectedSample>{report(0, poll), report(1, poll), report(2, poll)};
  };
  EXPECT_EQ(run(), 0);
  EXPECT_EQ(out_.str(), "{\"robot\":1,\"tick\":1}\n{\"robot\":1,\"tick\":2}\n");
  EXPECT_EQ(source_->polls, 2);
}

TEST_F(WatchTest, EchoWithoutCountRunsUntilAStopRequest) {
  command({"echo", "swarm_report", "--field", "tick", "--csv"});
  source_->produce = [&](int poll) {
    if (poll == 3) stop_ = true;
    return std::vector<InspectedSample>{report(0, poll)};
  };
  EXPECT_EQ(run(), 0);
  EXPECT_EQ(out_.str(), "tick\n1\n2\n3\n");
  EXPECT_EQ(source_->polls, 3);
}

TEST_F(WatchTest, RecordWritesEverySampleAndFlushesAfterEachPoll) {
  const std::string path = temp_path("watch-rec");
  command({"record", path.c_str(), "--topic", "swarm_report,swarm_status", "--seconds", "1", "--json"});
  uint64_t handed = 0;
  std::vector<uint64_t> on_disk;  // before each poll's samples: what the file holds
  source_->produce = [&](int poll) {
    RecordReader r;
    EXPECT_EQ(r.open(path), "");
    proto::RecordedSample s;
    std::string why;
    uint64_t n = 0;
    while (r.next(&s, &why)) ++n;
    EXPECT_EQ(why, "") << "poll " << poll;
    on_disk.push_back(n);
    handed += 3;
    return std::vector<InspectedSample>{report(0, poll), of_topic("swarm_status", WorldStatus{}),
                                        of_topic("swarm_status", WorldStatus{})};
  };
  ASSERT_EQ(run(), 0) << err_.str();
  // 10 polls of 100 ms, then one without waiting for what came with the end.
  ASSERT_EQ(source_->polls, 11);
  EXPECT_EQ(source_->timeouts.back(), 0);
  for (size_t i = 0; i < on_disk.size(); ++i) EXPECT_EQ(on_disk[i], 3 * i) << "poll " << i + 1;
  EXPECT_EQ(err_.str(), "swarm_inspect: recorded 33 samples to " + path +
                            " in 1.0 s: swarm_report 11 swarm_status 22\n");
  EXPECT_EQ(out_.str(), "{\"file\":\"" + path +
                            "\",\"samples\":33,\"topics\":{\"swarm_report\":11,\"swarm_status\":22}}\n");
  RecordReader r;
  ASSERT_EQ(r.open(path), "");
  EXPECT_EQ(r.header().domain(), 7u);
  EXPECT_EQ(r.header().started_ns(), FakeClock::kWallAtZero);
  EXPECT_EQ(r.header().topics_size(), 2);
  proto::RecordedSample s;
  std::string why;
  ASSERT_TRUE(r.next(&s, &why));
  EXPECT_EQ(s.topic(), "swarm_report");
  EXPECT_EQ(s.cdr(), "report 0 1");
  EXPECT_EQ(s.received_ns(), 1);
  uint64_t n = 1;
  while (r.next(&s, &why)) ++n;
  EXPECT_EQ(why, "");
  EXPECT_EQ(n, handed);
}

TEST_F(WatchTest, ARecordingThatCannotBeMadeGives1) {
  command({"record", "/nonexistent-dir/x.rec"});
  EXPECT_EQ(run(), 1);
  EXPECT_NE(err_.str().find("swarm_inspect: /nonexistent-dir/x.rec: cannot write"), std::string::npos)
      << err_.str();
  EXPECT_EQ(source_->polls, 0);
}

// hz's busy topics (here the frame) are read for the first --duty of
// every 10 s; the others (the report) all the time.
TEST_F(WatchTest, HzReadsTheBusyTopicsInBurstsByTheDutyCycle) {
  command({"hz", "--topic", "swarm_frame,swarm_report", "--seconds", "25", "--json"});
  source_->produce = [](int) {
    return std::vector<InspectedSample>{of_topic("swarm_frame", Frame{}), report(0, 1)};
  };
  ASSERT_EQ(run(), 0) << err_.str();
  EXPECT_EQ(source_->switches, (std::vector<Switch>{{1 * kSecond, "swarm_frame", false},
                                                    {10 * kSecond, "swarm_frame", true},
                                                    {11 * kSecond, "swarm_frame", false},
                                                    {20 * kSecond, "swarm_frame", true},
                                                    {21 * kSecond, "swarm_frame", false}}));
  const auto rows = out_lines();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0]["topic"], "swarm_frame");
  EXPECT_EQ(rows[0]["samples"], 30);  // 10 polls in each of the 3 bursts
  EXPECT_EQ(rows[0]["sampled"], true);
  EXPECT_EQ(rows[0]["bursts"], 3);
  EXPECT_EQ(rows[1]["topic"], "swarm_report");
  EXPECT_EQ(rows[1]["samples"], 250);
  EXPECT_EQ(rows[1]["sampled"], false);
}

TEST_F(WatchTest, HzAtDutyOneReadsEverythingAllTheTime) {
  command({"hz", "--seconds", "25", "--duty", "1", "--json"});
  EXPECT_EQ(run(), 0);
  EXPECT_TRUE(source_->switches.empty());
}

TEST_F(WatchTest, WithoutSecondsTheViewRefreshesOnceASecondUntilStopped) {
  command({"robots"});
  def_.out_tty = true;
  source_->produce = [&](int poll) {
    if (poll == 27) stop_ = true;
    return std::vector<InspectedSample>{};
  };
  ASSERT_EQ(run(), 0) << err_.str();
  const std::string out = out_.str();
  const auto count = [&](const std::string& what) {
    size_t n = 0;
    for (size_t at = out.find(what); at != std::string::npos; at = out.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("swarm_inspect robots ("), 3u);  // at 1 s, 2 s, and the last at the stop
  EXPECT_EQ(count("swarm_inspect robots (1 s)\n"), 1u);
  EXPECT_EQ(count("swarm_inspect robots (2 s)\n"), 1u);
  EXPECT_EQ(count("swarm_inspect robots (3 s)\n"), 1u);
  EXPECT_EQ(count("\033[H\033[2J"), 2u);  // the refreshes clear the terminal; the last view stays
}

TEST_F(WatchTest, AHostileSampleIsNamedOnceAndStillCounted) {
  command({"hz", "--topic", "swarm_report", "--seconds", "1", "--json"});
  source_->produce = [](int) {
    InspectedSample bad;
    bad.topic = "swarm_report";
    bad.why = "fitness out of range";
    return std::vector<InspectedSample>{bad};
  };
  ASSERT_EQ(run(), 0);
  EXPECT_EQ(err_.str(), "swarm_inspect: swarm_report: a sample fails the swarm's checks: fitness out of range\n");
  EXPECT_EQ(out_lines().at(0)["hostile"], 10);
}

TEST_F(WatchTest, GossipWritesTheOverlayForGraphvizAtTheEnd) {
  const std::string dot = temp_path("watch-overlay") + ".dot";
  path_ = dot;
  command({"gossip", "--seconds", "1", "--json", "--dot", dot.c_str()});
  source_->produce = [](int poll) { return std::vector<InspectedSample>{report(poll % 3, poll)}; };
  ASSERT_EQ(run(), 0) << err_.str();
  std::ifstream in(dot);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("0 -> 1;"), std::string::npos) << text;
  EXPECT_NE(text.find("2 -> 0;"), std::string::npos) << text;
  EXPECT_EQ(out_lines().at(0)["components"], 1);
}

}  // namespace
}  // namespace swarm::inspect
