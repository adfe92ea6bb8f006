// Tests of tools/study: TimeStepRefinement (DT/f with step counts times f, the probes) and
// FinalStateDifference (pairing across storage orders, RMS over mean radius, top profile).
#include "study/FinalStateDifference.h"
#include "study/TimeStepRefinement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace vbox::study {
namespace {

using Key = ir::SetParamOp::Key;

ir::Scene pushLikeScene() {
  ir::Scene scene;
  scene.name = "push.py";
  scene.add(ir::StartSceneOp{});
  scene.add(ir::SetParamOp{Key::Dt, 0.05, 0});
  scene.add(ir::SetParamOp{Key::PrintInterval, 50, 0});
  scene.add(ir::HistoryOp{3, 10, ir::HistQuantity::Kinetic, 0});
  scene.add(ir::RunOp{1000});
  scene.add(ir::RunOp{500});
  ir::RunUntilWallMovedOp push;
  push.wall = 1;
  push.xmove = 200;
  scene.add(push);
  scene.add(ir::StopOp{});
  return scene;
}

TEST(TimeStepRefinement, DividesDtAndMultipliesStepCounts) {
  const ir::Scene scene = pushLikeScene();
  const StudyProbes probes = chooseProbes(scene, "final.xyr");
  EXPECT_EQ(probes.residualHistory, 4); // one above the script's HIST 3
  EXPECT_EQ(probes.residualInterval, 30); // 1500 CYC steps / 50
  std::string why;
  auto refined = refineTimeStep(scene, 4, probes, why);
  ASSERT_TRUE(refined) << why;
  ASSERT_EQ(refined->ops.size(), scene.ops.size() + 2);
  EXPECT_DOUBLE_EQ(refined->ops[1].as<ir::SetParamOp>()->value, 0.0125);
  EXPECT_DOUBLE_EQ(refined->ops[2].as<ir::SetParamOp>()->value, 200); // PRINT every 200 steps
  EXPECT_EQ(refined->ops[3].as<ir::HistoryOp>()->interval, 40);
  const auto *residual = refined->ops[4].as<ir::HistoryOp>(); // before the first run
  ASSERT_TRUE(residual);
  EXPECT_EQ(residual->id, 4);
  EXPECT_EQ(residual->interval, 120);
  EXPECT_EQ(residual->quantity, ir::HistQuantity::Residual);
  EXPECT_EQ(refined->ops[5].as<ir::RunOp>()->steps, 4000);
  EXPECT_EQ(refined->ops[6].as<ir::RunOp>()->steps, 2000);
  EXPECT_DOUBLE_EQ(refined->ops[7].as<ir::RunUntilWallMovedOp>()->xmove, 200); // by distance
  const auto *exported = refined->ops[8].as<ir::ExportOp>(); // after the last run
  ASSERT_TRUE(exported);
  EXPECT_EQ(exported->path, "final.xyr");
  EXPECT_TRUE(exported->selector.all());
  EXPECT_TRUE(refined->ops[9].as<ir::StopOp>());
  EXPECT_TRUE(refined->phases.empty());
  EXPECT_FALSE(refined->analysed);
}

TEST(TimeStepRefinement, FactorOneKeepsTheScene) {
  const ir::Scene scene = pushLikeScene();
  std::string why;
  auto same = refineTimeStep(scene, 1, chooseProbes(scene, "final.xyr"), why);
  ASSERT_TRUE(same);
  EXPECT_DOUBLE_EQ(same->ops[1].as<ir::SetParamOp>()->value, 0.05);
  EXPECT_EQ(same->ops[5].as<ir::RunOp>()->steps, 1000);
}

TEST(TimeStepRefinement, RefusesSetFracAndScenesWithoutDt) {
  ir::Scene frac = pushLikeScene();
  frac.ops[1].as<ir::SetParamOp>()->key = Key::Frac;
  std::string why;
  EXPECT_FALSE(refineTimeStep(frac, 2, chooseProbes(frac, "f"), why));
  EXPECT_NE(why.find("SET FRAC"), std::string::npos);
  ir::Scene noDt = pushLikeScene();
  noDt.ops.erase(noDt.ops.begin() + 1);
  EXPECT_FALSE(refineTimeStep(noDt, 2, chooseProbes(noDt, "f"), why));
  EXPECT_NE(why.find("SET DT"), std::string::npos);
}

std::vector<FinalParticle> grid(double dx, double dy) {
  std::vector<FinalParticle> rows;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 5; ++j)
      rows.push_back({4.0 * i + dx, 4.0 * j + dy, j % 2 ? 2.0 : 1.0});
  return rows;
}

TEST(FinalStateDifference, PairsAcrossStorageOrder) {
  const std::vector<FinalParticle> finest = grid(0, 0);
  std::vector<FinalParticle> run = grid(0.3, 0.4); // every particle 0.5 m away
  std::reverse(run.begin(), run.end());
  const StateDifference d = compareFinalStates(finest, run);
  EXPECT_EQ(d.matched, finest.size());
  EXPECT_EQ(d.unmatched, 0u);
  EXPECT_NEAR(d.rmsOverMeanRadius, 0.5 / 1.4, 1e-12); // mean radius (3 x 1 + 2 x 2) / 5
  EXPECT_NEAR(d.binWidth, 5.6, 1e-12);
  EXPECT_NEAR(d.topProfileMax, 0.4, 1e-12);
}

TEST(FinalStateDifference, IdenticalStatesDifferByZero) {
  const StateDifference d = compareFinalStates(grid(0, 0), grid(0, 0));
  EXPECT_EQ(d.rmsOverMeanRadius, 0.0);
  EXPECT_EQ(d.topProfileMax, 0.0);
  EXPECT_EQ(d.unmatched, 0u);
}

TEST(FinalStateDifference, FarParticlesStayUnpaired) {
  std::vector<FinalParticle> run = grid(0, 0);
  run.front().x += 100; // beyond two largest radii of anything of its size
  const StateDifference d = compareFinalStates(grid(0, 0), run);
  EXPECT_EQ(d.unmatched, 2u); // one of each run
  EXPECT_EQ(d.rmsOverMeanRadius, 0.0);
}

} // namespace
} // namespace vbox::study
