#include "experiment/config.h"

#include <gtest/gtest.h>

#include <fstream>

namespace swarm::experiment {
namespace {

std::vector<ConfigError> parse(const std::string& text, proto::Experiment* out = nullptr) {
  ExperimentFile f;
  auto errors = f.parse(text, "exp.txtpb");
  if (out) *out = f.experiment();
  return errors;
}

TEST(ConfigTest, EmptyFileIsValidAndLeavesEverythingUnset) {
  proto::Experiment e;
  EXPECT_TRUE(parse("", &e).empty());
  EXPECT_FALSE(e.has_seed());
  EXPECT_FALSE(e.has_tau());
}

TEST(ConfigTest, ParsesNestedFields) {
  proto::Experiment e;
  const auto errors = parse(
      "seed: 7\nticks: 1000\nseasons: [2, 1, 3]\n"
      "tau { self_adaptive { min: 40 max: 4000 } }\n"
      "evolution { mu: 5 rho: 0.25 }\nradio { loss: 0.2 }\n",
      &e);
  ASSERT_TRUE(errors.empty()) << to_string(errors);
  EXPECT_EQ(e.seed(), 7u);
  EXPECT_EQ(e.seasons_size(), 3);
  EXPECT_EQ(e.tau().self_adaptive().max(), 4000u);
  EXPECT_EQ(e.evolution().mu(), 5u);
  EXPECT_DOUBLE_EQ(e.radio().loss(), 0.2);
}

TEST(ConfigTest, UnknownFieldNamesFileLineAndField) {
  const auto errors = parse("seed: 1\nevolution {\n  mew: 3\n}\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].file, "exp.txtpb");
  EXPECT_EQ(errors[0].line, 3);
  EXPECT_NE(errors[0].reason.find("mew"), std::string::npos) << errors[0].reason;
}

TEST(ConfigTest, WrongTypeIsReportedWithLine) {
  const auto errors = parse("seed: 1\nticks: \"many\"\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].line, 2);
}

TEST(ConfigTest, ZeroMuIsOutOfRangeAtItsLine) {
  const auto errors = parse("seed: 1\n\nevolution {\n  rho: 0.5\n  mu: 0\n}\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "evolution.mu");
  EXPECT_EQ(errors[0].line, 5);
  EXPECT_EQ(errors[0].to_string().rfind("exp.txtpb:5:", 0), 0u) << errors[0].to_string();
}

TEST(ConfigTest, GeneSpaceFieldsAreCheckedAtTheirLine) {
  proto::Experiment e;
  ASSERT_TRUE(parse("evolution { bounds: BOUNDED sigma_max: 2 weight_max: 4 }\n", &e).empty());
  EXPECT_EQ(e.evolution().bounds(), proto::Evolution::BOUNDED);
  EXPECT_EQ(e.evolution().weight_max(), 4.0);
  auto errors = parse("evolution {\n  bounds: FLOOR_ONLY\n  weight_max: 4\n}\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "evolution.bounds");
  EXPECT_EQ(errors[0].line, 2);
  errors = parse("evolution {\n  weight_max: 0.5\n}\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "evolution.weight_max");
  EXPECT_EQ(errors[0].line, 2);
  errors = parse("evolution { bounds: SOMETIMES }\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].reason.find("SOMETIMES"), std::string::npos) << errors[0].reason;
}

TEST(ConfigTest, TauMinAboveMaxIsRefused) {
  const auto errors = parse("tau { self_adaptive { min: 500 max: 100 } }\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "tau.self_adaptive.max");
  EXPECT_EQ(errors[0].line, 1);
}

TEST(ConfigTest, ProbabilitiesOutsideUnitIntervalAreRefused) {
  auto errors = parse("radio { loss: 1.5 }\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "radio.loss");
  errors = parse("evolution { rho: -0.1 }\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "evolution.rho");
}

TEST(ConfigTest, BadSeasonIsRefused) {
  const auto errors = parse("seasons: [1, 4]\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "seasons");
}

TEST(ConfigTest, MissingFileIsAnError) {
  ExperimentFile f;
  const auto errors = f.load("/nonexistent/exp.txtpb");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].to_string().find("no such file"), std::string::npos);
}

TEST(ConfigTest, ADeviceIsNoExperimentFile) {
  ExperimentFile f;
  const auto errors = f.load("/dev/zero");  // would be read forever
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].to_string().find("not a regular file"), std::string::npos);
}

TEST(ConfigTest, AFolderIsNoExperimentFile) {
  ExperimentFile f;
  const auto errors = f.load(::testing::TempDir());
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].to_string().find("is a folder"), std::string::npos) << errors[0].to_string();
}

TEST(ConfigTest, AHugeFileIsRefusedUnread) {
  const std::string path = ::testing::TempDir() + "/huge.txtpb";
  {
    std::ofstream out(path);
    for (int i = 0; i < 40000; ++i) out << "arena { obstacle { min_x: 1 min_y: 1 max_x: 2 max_y: 2 } }\n";
  }
  ExperimentFile f;
  const auto errors = f.load(path);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].to_string().find("at most 1048576"), std::string::npos) << errors[0].to_string();
}

// The name becomes a folder under runs/: nothing that leaves it.
TEST(ConfigTest, ANameThatIsNoPlainFolderNameIsRefusedAtItsLine) {
  for (const char* bad : {"../../x", "a/b", ".hidden", "", "caf\xc3\xa9", "tab\there"}) {
    const auto errors = parse(std::string("ticks: 5\nname: \"") + bad + "\"\n");
    ASSERT_EQ(errors.size(), 1u) << bad;
    EXPECT_EQ(errors[0].field, "name") << bad;
    EXPECT_EQ(errors[0].line, 2) << bad;
  }
  EXPECT_TRUE(parse("name: \"season1-tau_256.v2\"\n").empty());
  EXPECT_TRUE(run_name_is_plain(std::string(100, 'a')));
  EXPECT_FALSE(run_name_is_plain(std::string(101, 'a')));
}

// Values no run could use are refused at their field: a body faster than
// 1e300 a tick, an evaluation or a radio delay of 4e9 ticks.
TEST(ConfigTest, PhysicallyImpossibleValuesAreRefused) {
  const std::pair<const char*, const char*> bad[] = {
      {"body { max_speed: 1e300 }", "body.max_speed"},
      {"body { diameter: 2000 }", "body.diameter"},
      {"arena { width: 1e9 }", "arena.width"},
      {"plants { radius: 1e6 }", "plants.radius"},
      {"tau { fixed: 4000000000 }", "tau.fixed"},
      {"tau { self_adaptive { max: 4000000000 } }", "tau.self_adaptive.max"},
      {"newscast { period: 4000000000 }", "newscast.period"},
      {"radio { delay: 4000000000 }", "radio.delay"},
  };
  for (const auto& [text, field] : bad) {
    const auto errors = parse(text);
    ASSERT_EQ(errors.size(), 1u) << text;
    EXPECT_EQ(errors[0].field, field) << text << ": " << errors[0].to_string();
  }
  EXPECT_TRUE(parse("body { max_speed: 4 diameter: 9 } tau { fixed: 10000000 } radio { delay: 100000 }").empty());
}

TEST(ConfigTest, ErrorAtPointsAtNestedField) {
  ExperimentFile f;
  ASSERT_TRUE(f.parse("seed: 3\ntau {\n  self_adaptive {\n    min: 9000\n  }\n}\n", "x").empty());
  const auto e = f.error_at("tau.self_adaptive.min", "must be <= max");
  EXPECT_EQ(e.line, 4);
  // Not set at all: no line, but the field is still named.
  const auto e2 = f.error_at("evolution.mu", "bad");
  EXPECT_EQ(e2.line, 0);
  EXPECT_EQ(e2.field, "evolution.mu");
}

}  // namespace
}  // namespace swarm::experiment
