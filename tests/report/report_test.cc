#include "report/report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "util/output_file.h"
#include "report/gnuplot_figures.h"
#include "report/results.h"
#include "report/results_render.h"
#include "report/run_set.h"
#include "monitor/run_outputs.h"
#include "monitor/summary.h"
#include "tests/slurp.h"

namespace swarm::report {
namespace {
namespace fs = std::filesystem;

using test::slurp;

void spit(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// ---------------------------------------------------------------- synthetic runs

struct PhaseSpec {
  int season;
  uint64_t start;
  double plateau;
  int64_t convergence = 0;  // -1: the runner counted no sample in the phase
};

// A run folder as swarm_run writes it: summary.json and timeseries.csv with
// `rows` samples every 10,000 ticks; F_W rises linearly to `plateau`.
void write_run(const fs::path& root, const std::string& scenario, const std::string& tau,
               uint64_t seed, double plateau, int64_t convergence,
               std::vector<PhaseSpec> phases = {}, int rows = 10, bool complete = true) {
  const fs::path dir = root / scenario / ("tau-" + tau) / ("seed-" + std::to_string(seed));
  if (phases.empty()) phases = {{1, 0, plateau}};
  proto::RunSummary s;
  s.set_name(scenario);
  s.set_seed(seed);
  s.set_tau_mode(tau);
  s.set_ticks_planned(100000);
  s.set_ticks_done(complete ? 100000 : rows * 10000);
  s.set_complete(complete);
  s.set_robots(10);
  s.mutable_overall()->set_plateau(plateau);
  s.mutable_overall()->set_convergence_ticks(convergence);
  for (size_t k = 0; k < phases.size(); ++k) {
    auto* p = s.add_phases();
    p->set_season(phases[k].season);
    p->set_start_tick(phases[k].start);
    p->set_end_tick(k + 1 < phases.size() ? phases[k + 1].start : 100000);
    p->set_plateau(phases[k].plateau);
    p->set_convergence_ticks(phases[k].convergence);
  }
  spit(dir / "summary.json", monitor::to_json(s));
  std::string csv = monitor::RunOutputs::timeseries_header();
  for (int i = 1; i <= rows; ++i) {
    const uint64_t tick = i * 10000;
    int season = phases[0].season;
    for (const auto& p : phases) {
      if (tick >= p.start) season = p.season;
    }
    std::ostringstream row;
    // tick,season,fitness,fitness_w,mean_tau,plants_per_tick,robots_present,
    // mean_cache_fill,gossip_*,evaluations, then 8 tau bins (10 robots),
    // then the overlay (one component of 10, in-degree 9, items 150 ticks old).
    row << tick << "," << season << ",1," << plateau * i / rows << "," << 99 + i << ",0.5,10,20,1,1,0," << i
        << ",0,0,4,6,0,0,0,0,1,10,9,150\n";
    csv += row.str();
  }
  spit(dir / "timeseries.csv", csv);
}

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("swarm_report_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    runs_ = dir_ / "runs";
    out_ = dir_ / "out";
  }
  void TearDown() override { fs::remove_all(dir_); }

  // season1: fixed-64 plateaus 1,2,3 (mean 2); adaptive 4,4,4 -> static 4.
  // season2: fixed-64 plateaus 10,10 -> static 10. (No season3.)
  // dynamic12: two phases, season 1 then 2, at 50,000 ticks.
  void write_grid() {
    for (uint64_t s = 1; s <= 3; ++s) {
      write_run(runs_, "season1", "fixed-64", s, static_cast<double>(s), 10000 * s);
      write_run(runs_, "season1", "adaptive", s, 4.0, 20000);
    }
    write_run(runs_, "season2", "fixed-64", 1, 10.0, -1);
    write_run(runs_, "season2", "fixed-64", 2, 10.0, 30000);
    write_run(runs_, "dynamic12", "adaptive", 1, 6.0, 40000, {{1, 0, 2.0}, {2, 50000, 5.0}});
    write_run(runs_, "dynamic12", "adaptive", 2, 8.0, 40000, {{1, 0, 3.0}, {2, 50000, 7.0}});
  }

  fs::path dir_, runs_, out_;
};

TEST_F(ReportTest, LoadsRunsInDisplayOrderWithFractionsOfRobots) {
  write_grid();
  const RunSet set = load_runs(runs_.string());
  ASSERT_EQ(set.runs.size(), 10u);
  EXPECT_EQ(set.runs[0].scenario, "season1");
  EXPECT_EQ(set.runs[0].tau_label, "fixed-64");
  EXPECT_EQ(set.runs[3].tau_label, "adaptive");
  EXPECT_EQ(set.runs[6].scenario, "season2");
  EXPECT_EQ(set.runs[8].scenario, "dynamic12");
  const report::Run& r = set.runs[0];
  ASSERT_EQ(r.ticks.size(), 10u);
  EXPECT_EQ(r.ticks[0], 10000u);
  EXPECT_DOUBLE_EQ(r.fitness_w[9], 1.0);
  EXPECT_DOUBLE_EQ(r.tau_fraction[0][2], 0.4);  // tau_64_127 = 4 of 10 robots
  EXPECT_DOUBLE_EQ(r.tau_fraction[0][3], 0.6);
  EXPECT_TRUE(set.notes.empty());
}

TEST_F(ReportTest, OrderPutsStaticScenariosAndFixedTausFirst) {
  EXPECT_TRUE(scenario_before("season2", "season10"));
  EXPECT_TRUE(scenario_before("season3", "dynamic123"));
  EXPECT_TRUE(scenario_before("dynamic123", "dynamic132"));
  EXPECT_TRUE(tau_before("fixed-64", "fixed-128"));
  EXPECT_TRUE(tau_before("fixed-2048", "adaptive"));
  EXPECT_FALSE(tau_before("adaptive", "fixed-64"));
}

TEST_F(ReportTest, BadTimeseriesIsNotedWithFileAndLineAndLeftOut) {
  write_run(runs_, "season1", "fixed-64", 1, 1.0, 1);
  write_run(runs_, "season1", "fixed-64", 2, 1.0, 1);
  const fs::path bad = runs_ / "season1" / "tau-fixed-64" / "seed-2" / "timeseries.csv";
  spit(bad, monitor::RunOutputs::timeseries_header() + "10000,1,2\n");
  fs::create_directories(runs_ / "season1" / "tau-fixed-64" / "seed-3");  // not started
  const RunSet set = load_runs(runs_.string());
  ASSERT_EQ(set.runs.size(), 1u);
  ASSERT_EQ(set.notes.size(), 2u);
  EXPECT_NE(set.notes[0].find(bad.string() + ":2: expected 24 fields"), std::string::npos)
      << set.notes[0];
  EXPECT_NE(set.notes[1].find("seed-3: no summary.json"), std::string::npos) << set.notes[1];
}

// Any run file may be X.csv.zst (util/output_file.h); the report reads
// it as it reads X.csv, and names it when it is cut short.
TEST_F(ReportTest, ReadsACompressedTimeseriesAndNamesATruncatedOne) {
  write_run(runs_, "season1", "fixed-64", 1, 1.0, 1);
  write_run(runs_, "season1", "fixed-64", 2, 1.0, 1);
  for (uint64_t seed : {1, 2}) {
    const fs::path ts =
        runs_ / "season1" / "tau-fixed-64" / ("seed-" + std::to_string(seed)) / "timeseries.csv";
    const std::string text = slurp(ts);
    util::OutputFile f;
    ASSERT_EQ(f.open(ts.string(), util::Compression::kZstd, false, 0), "");  // removes the plain one
    f.write(text);
    f.close();
    if (seed == 2) fs::resize_file(ts.string() + ".zst", fs::file_size(ts.string() + ".zst") - 3);
  }
  const RunSet set = load_runs(runs_.string());
  ASSERT_EQ(set.runs.size(), 1u);
  EXPECT_EQ(set.runs[0].ticks.size(), 10u);
  ASSERT_EQ(set.notes.size(), 1u);
  EXPECT_NE(set.notes[0].find("seed-2/timeseries.csv.zst: ends inside a zstd frame"),
            std::string::npos)
      << set.notes[0];
}

TEST_F(ReportTest, IncompleteRunIsNotedAndAlignedToTheSharedTicks) {
  write_run(runs_, "season1", "fixed-64", 1, 2.0, 1);
  write_run(runs_, "season1", "fixed-64", 2, 4.0, 1, {}, 4, /*complete=*/false);
  const RunSet set = load_runs(runs_.string());
  ASSERT_EQ(set.runs.size(), 2u);
  ASSERT_EQ(set.notes.size(), 1u);
  EXPECT_NE(set.notes[0].find("incomplete (40000 of 100000 ticks)"), std::string::npos);
  const Band b = aggregate({fitness_series(set.runs[0]), fitness_series(set.runs[1])});
  EXPECT_EQ(b.ticks.size(), 4u);
  EXPECT_EQ(b.ticks.back(), 40000u);
  EXPECT_DOUBLE_EQ(b.mean.back(), (0.8 + 4.0) / 2);
  const Results res = summarise(set.runs);
  EXPECT_EQ(res.incomplete, 1);
  EXPECT_EQ(res.scenarios[0].rows[0].incomplete, 1);
}

TEST_F(ReportTest, StaticPlateauIsTheBestMeanOverTauSettings) {
  write_grid();
  const Results res = summarise(load_runs(runs_.string()).runs);
  ASSERT_EQ(res.static_plateau.size(), 2u);
  EXPECT_DOUBLE_EQ(res.static_plateau.at(1).value, 4.0);
  EXPECT_EQ(res.static_plateau.at(1).tau_label, "adaptive");
  EXPECT_DOUBLE_EQ(res.static_plateau.at(2).value, 10.0);
}

TEST_F(ReportTest, DynamicPhasesAreNormalisedByTheStaticPlateau) {
  write_grid();
  const Results res = summarise(load_runs(runs_.string()).runs);
  ASSERT_EQ(res.scenarios.size(), 3u);
  const ScenarioTable& d = res.scenarios[2];
  EXPECT_EQ(d.scenario, "dynamic12");
  EXPECT_TRUE(d.dynamic);
  EXPECT_EQ(d.phase_seasons, (std::vector<int>{1, 2}));
  EXPECT_EQ(d.switch_ticks, (std::vector<uint64_t>{50000}));
  ASSERT_EQ(d.rows.size(), 1u);
  ASSERT_EQ(d.rows[0].normalised.size(), 2u);
  // season 1: 2/4, 3/4 -> 0.625; season 2: 5/10, 7/10 -> 0.6.
  EXPECT_DOUBLE_EQ(d.rows[0].normalised[0].mean, 0.625);
  EXPECT_DOUBLE_EQ(d.rows[0].normalised[1].mean, 0.6);
  EXPECT_NEAR(d.rows[0].normalised[1].half_width, 12.706 * std::sqrt(0.02) / std::sqrt(2.0),
              1e-9);

  // The time series divided sample by sample by its season's plateau.
  const RunSet set = load_runs(runs_.string());
  std::map<int, double> sp = {{1, 4.0}, {2, 10.0}};
  Series s;
  ASSERT_EQ(normalised_series(set.runs[8], sp, &s), "");
  EXPECT_DOUBLE_EQ(s.values[0], 0.6 / 4.0);   // tick 10,000: season 1, F_W = 6 * 1/10
  EXPECT_DOUBLE_EQ(s.values[5], 3.6 / 10.0);  // tick 60,000: season 2
  sp.erase(2);
  EXPECT_NE(normalised_series(set.runs[8], sp, &s).find("season 2"), std::string::npos);
}

TEST_F(ReportTest, PhaseWithoutASampleIsLeftOutOfTheNormalisedMean) {
  write_run(runs_, "season1", "adaptive", 1, 4.0, 1);
  write_run(runs_, "season2", "adaptive", 1, 10.0, 1);
  write_run(runs_, "dynamic12", "adaptive", 1, 6.0, 1, {{1, 0, 2.0}, {2, 50000, 5.0}});
  write_run(runs_, "dynamic12", "adaptive", 2, 6.0, 1, {{1, 0, 3.0}, {2, 50000, 0.0, -1}});
  const Results res = summarise(load_runs(runs_.string()).runs);
  const TauRow& row = res.scenarios[2].rows[0];
  EXPECT_EQ(row.normalised[0].n, 2);
  EXPECT_EQ(row.normalised[1].n, 1);
  EXPECT_DOUBLE_EQ(row.normalised[1].mean, 0.5);
}

TEST_F(ReportTest, MarkdownTableHoldsTheExpectedNumbers) {
  write_grid();
  Results res = summarise(load_runs(runs_.string()).runs);
  res.runs_root = runs_.string();
  const std::string md = render_markdown(res, {"fig_season1"}, "");
  // fixed-64: plateaus 1,2,3 -> 2 +- 4.303/sqrt(3) = 2.484; convergence
  // 10000,20000,30000 -> 20000 +- 4.303 * 10000 / sqrt(3) = 24843.
  EXPECT_NE(md.find("| fixed-64 | 3 | 2.000 ± 2.484 | 20000 ± 24843 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| adaptive | 3 | 4.000 ± 0.000 | 20000 ± 0 |"), std::string::npos) << md;
  // season2: one of two runs has no sample (convergence -1): not in the means.
  EXPECT_NE(md.find("| fixed-64 | 2 (1 without a sample) | 10.000 (n=1, no CI) | 30000 (n=1, "
                    "no CI) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| tau | runs (n) | plateau | convergence (ticks) | season 1 normalised | "
                    "season 2 normalised |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| adaptive | 2 | 7.000 ± 12.706 | 40000 ± 0 | 0.625 ± 1.588 | 0.600 ± 1.271 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("![season1: F_W over time per tau setting](fig_season1.png)"),
            std::string::npos);
  EXPECT_EQ(md.find("fig_season2.png"), std::string::npos);  // not drawn: not linked
  EXPECT_NE(md.find("season 1 = 4.000 (tau-adaptive)"), std::string::npos);

  const std::string csv = render_csv(res);
  EXPECT_NE(csv.find("scenario,tau,runs,incomplete,plateau_runs,plateau_mean,plateau_ci95,convergence_runs,"
                     "convergence_mean,convergence_ci95,phase1_season,phase1_norm_mean,"
                     "phase1_norm_ci95,phase2_season,phase2_norm_mean,phase2_norm_ci95\n"),
            std::string::npos);
  EXPECT_NE(csv.find("season1,fixed-64,3,0,3,2,2.48434,3,20000,24843.4,,,,,,\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("dynamic12,adaptive,2,0,2,7,12.706,2,40000,0,1,0.625,1.58825,2,0.6,1.2706\n"),
            std::string::npos)
      << csv;
}

TEST_F(ReportTest, MissingStaticSeasonSkipsTheNormalisedFigure) {
  write_run(runs_, "season1", "adaptive", 1, 4.0, 1);
  write_run(runs_, "dynamic13", "adaptive", 1, 6.0, 1, {{1, 0, 2.0}, {3, 50000, 5.0}});
  const RunSet set = load_runs(runs_.string());
  Results res = summarise(set.runs);
  std::vector<std::string> notes;
  const auto figs = make_figures(set.runs, res, "pngcairo", &notes);
  std::vector<std::string> names;
  for (const auto& f : figs) names.push_back(f.name);
  EXPECT_EQ(names, (std::vector<std::string>{"fig_season1", "fig_season1_tau", "fig_dynamic13",
                                             "fig_dynamic13_tau"}));
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("fig_dynamic13_normalised skipped: no static plateau for season3"),
            std::string::npos)
      << notes[0];
  ASSERT_EQ(res.notes.size(), 1u);
  EXPECT_NE(res.notes[0].find("season 3"), std::string::npos);
  EXPECT_EQ(res.scenarios[1].rows[0].normalised[1].n, 0);
  EXPECT_DOUBLE_EQ(res.scenarios[1].rows[0].normalised[0].mean, 0.5);
}

TEST_F(ReportTest, FigureDataHoldsTheBandAndTheScriptPlotsIt) {
  write_grid();
  const RunSet set = load_runs(runs_.string());
  const Results res = summarise(set.runs);
  std::vector<std::string> notes;
  const auto figs = make_figures(set.runs, res, "pngcairo", &notes);
  const auto it = std::find_if(figs.begin(), figs.end(),
                               [](const Figure& f) { return f.name == "fig_season1"; });
  ASSERT_NE(it, figs.end());
  // Last sample of fixed-64: F_W = 1,2,3 -> mean 2, band 2 -+ 2.48434.
  EXPECT_NE(it->data.find("100000 2 -0.484338 4.48434\n"), std::string::npos) << it->data;
  EXPECT_NE(it->script.find("set output 'fig_season1.png'"), std::string::npos);
  EXPECT_NE(it->script.find("title 'tau-fixed-64 (n=3)'"), std::string::npos);
  EXPECT_NE(it->script.find("title 'tau-adaptive (n=3)'"), std::string::npos);
  const auto norm = std::find_if(figs.begin(), figs.end(), [](const Figure& f) {
    return f.name == "fig_dynamic12_normalised";
  });
  ASSERT_NE(norm, figs.end());
  EXPECT_NE(norm->script.find("set arrow from 50, graph 0 to 50, graph 1"), std::string::npos)
      << norm->script;
  const auto tau = std::find_if(figs.begin(), figs.end(),
                                [](const Figure& f) { return f.name == "fig_season1_tau"; });
  ASSERT_NE(tau, figs.end());
  // cumulative fractions: 0, 0, 0.4, 1, 1, 1, 1, 1, then mean tau 100 (99 + the row number).
  EXPECT_NE(tau->data.find("10000 0 0 0.4 1 1 1 1 1 100\n"), std::string::npos) << tau->data;
  EXPECT_TRUE(notes.empty());
}

TEST_F(ReportTest, NoRunsExitsOne) {
  fs::create_directories(runs_);
  std::ostringstream log;
  ReportOptions opt{runs_.string(), out_.string(), "gnuplot"};
  EXPECT_EQ(write_report(opt, log), 1);
  EXPECT_NE(log.str().find("no runs found"), std::string::npos);
}

TEST_F(ReportTest, WithoutGnuplotTheTableIsStillWritten) {
  write_grid();
  std::ostringstream log;
  ReportOptions opt{runs_.string(), out_.string(), (dir_ / "no-such-gnuplot").string()};
  ASSERT_EQ(write_report(opt, log), 0) << log.str();
  const std::string md = slurp(out_ / "results.md");
  EXPECT_NE(md.find("Figures were skipped"), std::string::npos);
  EXPECT_NE(md.find("| fixed-64 | 3 | 2.000 ± 2.484 |"), std::string::npos);
  EXPECT_EQ(md.find(".png)"), std::string::npos);
  EXPECT_TRUE(fs::exists(out_ / "results.csv"));
  EXPECT_TRUE(fs::exists(out_ / "fig_season1.gp"));
  EXPECT_TRUE(fs::exists(out_ / "fig_season1.dat"));
  EXPECT_FALSE(fs::exists(out_ / "fig_season1.png"));
  EXPECT_NE(log.str().find("warning: Figures were skipped"), std::string::npos);
}

TEST_F(ReportTest, WithGnuplotFiguresArePngFiles) {
  if (find_program("gnuplot").empty()) GTEST_SKIP() << "gnuplot is not installed";
  write_grid();
  std::ostringstream log;
  ReportOptions opt{runs_.string(), out_.string(), "gnuplot"};
  ASSERT_EQ(write_report(opt, log), 0) << log.str();
  for (const char* name : {"fig_season1", "fig_season2", "fig_dynamic12",
                           "fig_dynamic12_normalised", "fig_season1_tau", "fig_dynamic12_tau"}) {
    const std::string png = slurp(out_ / (std::string(name) + ".png"));
    ASSERT_GT(png.size(), 8u) << name << "\n" << log.str() << slurp(out_ / "gnuplot.log");
    EXPECT_EQ(png.substr(1, 3), "PNG") << name;
  }
  const std::string md = slurp(out_ / "results.md");
  EXPECT_NE(md.find("(fig_dynamic12_normalised.png)"), std::string::npos);
  EXPECT_EQ(md.find("Figures were skipped"), std::string::npos);
  EXPECT_EQ(slurp(out_ / "gnuplot.log"), "");  // no gnuplot warnings either
}

}  // namespace
}  // namespace swarm::report
