// Tests of runtime/progress: the STEPBAR line in each mode, ETA arithmetic, the summary block and JSON.
#include "progress/RunSummary.h"
#include "progress/StepBar.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

using namespace vbox::progress;

namespace {

struct Fake {
  std::string out;
  double now = 100;
  StepBar bar(StepBarMode mode) {
    return StepBar(
        mode, [this](std::string_view s) { out += s; }, [this] { return now; });
  }
};

} // namespace

TEST(StepBar, LogModeWritesOnePlainLinePerReport) {
  Fake f;
  StepBar bar = f.bar(StepBarMode::Log);
  bar.beginPhase("CYC 5000", 0);
  f.now += 10;
  bar.report(1000, 0.2);
  f.now += 10;
  bar.report(2000, 0.4);
  bar.endPhase(2000);
  EXPECT_EQ(f.out, "CYC 5000  step 1000   20.0%  100 steps/s  ETA 0:40\n"
                   "CYC 5000  step 2000   40.0%  100 steps/s  ETA 0:30\n");
}

TEST(StepBar, LiveModeRewritesOneLineAtMostTenTimesASecond) {
  Fake f;
  StepBar bar = f.bar(StepBarMode::Live);
  bar.beginPhase("IMPLE wall 1", 6000);
  f.now += 4;
  bar.report(7000, 0.5);
  f.now += 0.01;
  bar.report(7010, 0.5); // too soon: not drawn
  f.now += 4;
  bar.report(8000, 1.0);
  bar.endPhase(8000);
  EXPECT_EQ(f.out, "\rIMPLE wall 1  step 7000   50.0%  250 steps/s  ETA 0:04\x1b[K"
                   "\rIMPLE wall 1  step 8000  100.0%  250 steps/s  ETA 0:00\x1b[K\n");
}

TEST(StepBar, QuietWritesNothing) {
  Fake f;
  StepBar bar = f.bar(StepBarMode::Quiet);
  bar.beginPhase("CYC 10", 0);
  bar.report(5, 0.5);
  bar.endPhase(10);
  EXPECT_EQ(f.out, "");
  EXPECT_EQ(stepBarModeFor(-1, false), StepBarMode::Log) << "not a terminal: a batch log";
  EXPECT_EQ(stepBarModeFor(-1, true), StepBarMode::Quiet);
}

TEST(StepBar, Durations) {
  EXPECT_EQ(StepBar::formatDuration(0), "0:00");
  EXPECT_EQ(StepBar::formatDuration(245), "4:05");
  EXPECT_EQ(StepBar::formatDuration(3723), "1:02:03");
  EXPECT_EQ(StepBar::formatDuration(-1), "--");
}

TEST(RunSummary, BlockAndJsonCarryTheSameNumbers) {
  RunSummary s;
  s.script = "push.py";
  s.particles = 52310;
  s.steps = 46000;
  s.simulatedTime = 2300;
  s.wallSeconds = 3723;
  s.threads = 2;
  s.intactBonds = 150321;
  s.brokenBonds = 2213;
  s.energyResidual = 3.1e-4;
  EXPECT_DOUBLE_EQ(s.particleStepsPerSecond(), 52310.0 * 46000 / 3723);
  EXPECT_EQ(formatSummary(s), "run finished\n"
                              "  particles          52310\n"
                              "  steps              46000   (simulated 2300 s)\n"
                              "  wall time          1:02:03   (3723.000 s, 2 threads)\n"
                              "  particle-steps/s   6.46e+05\n"
                              "  bonds              intact 150321, broken 2213\n"
                              "  energy residual    3.10e-04\n");
  auto j = nlohmann::json::parse(summaryJson(s));
  EXPECT_EQ(j["particles"], 52310);
  EXPECT_EQ(j["steps"], 46000);
  EXPECT_EQ(j["particle_steps"], 52310ull * 46000);
  EXPECT_EQ(j["bonds_intact"], 150321);
  EXPECT_EQ(j["bonds_broken"], 2213);
  EXPECT_DOUBLE_EQ(j["energy_residual"].get<double>(), 3.1e-4);
  EXPECT_DOUBLE_EQ(j["particle_steps_per_s"].get<double>(), 52310.0 * 46000 / 3723);
  EXPECT_EQ(j["stop_reason"], "");
}

TEST(RunSummary, StoppedRunSaysWhy) {
  RunSummary s;
  s.stopReason = "SIGTERM; resume with RES data/0000012000.sav";
  s.exitCode = 0;
  EXPECT_EQ(formatSummary(s).rfind("run stopped: SIGTERM; resume with RES data/0000012000.sav\n", 0), 0u);
  EXPECT_FALSE(writeSummaryJson(s, "/nonexistent/summary.json").ok());
}

TEST(RunSummary, InstabilityStopNamesTheRestoredStateAndTheStepsRun) {
  RunSummary s; // tests/stability/linear_stiff_at.py: the guard stops step 876 of 2000
  s.stopReason = "instability";
  s.exitCode = 3;
  s.steps = 875;
  s.restored = true;
  s.restoredStep = 0;
  const std::string text = formatSummary(s);
  EXPECT_NE(text.find("steps              875"), std::string::npos);
  EXPECT_NE(text.find("last good state    step 0, restored and saved"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(summaryJson(s)).value("restored_step", 99), 0);
  s.restored = false;
  EXPECT_EQ(formatSummary(s).find("last good state"), std::string::npos);
  EXPECT_FALSE(nlohmann::json::parse(summaryJson(s)).contains("restored_step"));
}

TEST(RunSummary, WallCrossingsAreARowAndAKeyOnlyWhenThereAreSome) {
  RunSummary s;
  EXPECT_EQ(formatSummary(s).find("wall crossings"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(summaryJson(s))["wall_crossings"], 0);
  s.wallCrossings = 16; // CApi.FastWallCrossingsAreCountedAndWarnedOnce at 2000 m/s
  EXPECT_NE(formatSummary(s).find("wall crossings     16   (particles driven through a wall"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(summaryJson(s))["wall_crossings"], 16);
}

TEST(RunSummary, ResidualAboveATenthIsFlaggedAsUntrustworthy) {
  RunSummary s;
  s.energyResidual = 0.87; // the 2000 m/s wall of tests/stability/fast_wall.py at DT 1e-3
  EXPECT_NE(formatSummary(s).find("energy residual    8.70e-01   (above 0.1: energy does not balance"),
            std::string::npos);
  s.energyResidual = 0.034; // the largest residual of a stable suite run
  EXPECT_EQ(formatSummary(s).find("not trustworthy"), std::string::npos);
}
