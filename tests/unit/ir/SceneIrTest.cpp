// Tests of the Scene IR: values, printer, verifier, and the material-table and feature-set
// passes on the manual's push scene (chapter 3) built op by op as BuildScene does.
#include "ir/BuildScene.h"
#include "ir/Passes.h"
#include "ir/Printer.h"
#include "ir/Verifier.h"

#include "Checker.h"
#include "Parser.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

namespace vbox::ir {
namespace {

Range span(double lo, double hi) { return {Value(lo), Value(hi)}; }

Selector yBand(double lo, double hi) {
  SelectorTerm term;
  term.y = span(lo, hi);
  return {{term}};
}

Selector groupOnly(int group) {
  SelectorTerm term;
  term.kind = SelectorTerm::Kind::Group;
  term.group = group;
  return {{term}};
}

SetParamOp param(SetParamOp::Key key, double value, double value2 = 0) {
  return {key, value, value2};
}

/// The manual's push.py (seed lines 206-268), ops as the builder resolves them.
Scene pushScene() {
  Scene s;
  s.name = "push.py";
  using Key = SetParamOp::Key;
  s.add(StartSceneOp{}, {206, 1});
  s.add(param(Key::Disk, 0), {208, 1});
  s.add(SetBoxOp{0, 41000, 0, 11000, 0, 0, 0}, {210, 1});
  s.add(CreateWallOp{0, 0, 10, 40000, 10, 0, 0, 0, 5}, {212, 1});
  s.add(CreateWallOp{1, 10, 10000, 10, 10, 0, 0, 0, 7}, {213, 1});
  s.add(CreateWallOp{2, 40000, 10, 40000, 10000, 0, 0, 0, 3}, {214, 1});
  s.add(GenerateOp{100000, {60, 80}, span(10, 40000), span(10, 10000), 5, s.group("ball_rand")},
        {216, 1});
  SetPropertiesOp hertz;
  hertz.density = 2.5e3;
  hertz.fric = 0.0;
  hertz.shear = 2.9e9;
  hertz.poiss = 0.2;
  hertz.damp = 0.4;
  hertz.model = ContactModel::Hertz;
  s.add(hertz, {227, 1});
  s.add(param(Key::Dt, 5e-2), {229, 1});
  s.add(param(Key::Gravity, 0.0, -9.8), {229, 1});
  s.add(param(Key::VtkInterval, 1000), {231, 1});
  s.add(param(Key::PsInterval, 1000), {233, 1});
  s.add(param(Key::PrintInterval, 1000), {235, 1});
  s.add(RunOp{5000}, {237, 1});
  s.add(DeleteOp{yBand(4000, 999000)}, {239, 1});
  s.add(RunOp{1000}, {241, 1});
  CreateBondsOp bonds;
  bonds.ebmod = bonds.gbmod = 2e8;
  bonds.tstrength = 2e7;
  bonds.sstrength = 4e7;
  s.add(bonds, {247, 1});
  SetPropertiesOp bondFric;
  bondFric.fric = 0.3;
  s.add(bondFric, {247, 1});
  for (int band = 0; band < 9; ++band) {
    SetPropertiesOp colour;
    colour.colour = band;
    colour.selector = yBand(500.0 * band, 500.0 * (band + 1));
    s.add(colour, {static_cast<std::uint32_t>(249 + band), 1});
  }
  for (int id = 0; id < 3; ++id) {
    ModifyWallOp fric;
    fric.id = id;
    fric.fric = 0.3;
    s.add(fric, {static_cast<std::uint32_t>(260 + id), 1});
  }
  ModifyWallOp push;
  push.id = 1;
  push.xv = 2.0;
  s.add(push, {264, 1});
  s.add(RunUntilWallMovedOp{1, 10000, 0, 2000.0, 1000.0, 1000.0, 1000.0}, {266, 1});
  s.add(StopOp{}, {268, 1});
  return s;
}

bool analyse(Scene &scene, std::vector<Issue> &issues) {
  ScenePassManager passes;
  passes.add(createVerifierPass());
  passes.add(createMaterialTablePass());
  passes.add(createFeatureSetPass());
  passes.add(createStabilityEstimatePass());
  return passes.run(scene, issues);
}

std::string messages(const std::vector<Issue> &issues) {
  std::string text;
  for (const Issue &issue : issues)
    text += std::to_string(issue.loc.line) + ": " + issue.message + "\n";
  return text;
}

TEST(Value, FoldsConstantsAndKeepsTopSymbolic) {
  using S = ValueStep;
  Value folded = Value::expression({{S::Number, 4000}, {S::Number, 500}, {S::Sub}});
  EXPECT_EQ(folded.literal(), 3500.0);
  Value top = Value::expression({{S::Top}, {S::Number, 1000}, {S::Number, 2}, {S::Mul}, {S::Sub}});
  EXPECT_FALSE(top.literal());
  EXPECT_TRUE(top.dependsOnTop());
  EXPECT_EQ(top.str(), "{top} - 2000");
  EXPECT_DOUBLE_EQ(top.evaluate(0, 0, 0, 4321.5), 2321.5);
  Value scaled = Value::expression({{S::Top}, {S::Number, 1}, {S::Sub}, {S::Number, 2}, {S::Div}});
  EXPECT_EQ(scaled.str(), "({top} - 1) / 2");
  EXPECT_EQ(Value::expression({{S::Top}, {S::Negate}}).str(), "-{top}");
}

TEST(Value, NumbersPrintShortestRoundTrip) {
  EXPECT_EQ(formatNumber(0.05), "0.05");
  EXPECT_EQ(formatNumber(2.9e9), "2.9e+09");
  EXPECT_EQ(formatNumber(41000), "41000");
  EXPECT_EQ(formatNumber(1e-6), "1e-06");
  EXPECT_EQ(formatNumber(-9.8), "-9.8");
}

TEST(Verifier, AcceptsThePushScene) {
  Scene scene = pushScene();
  std::vector<Issue> issues;
  EXPECT_TRUE(verifyScene(scene, issues)) << messages(issues);
}

TEST(Verifier, ReportsBrokenInvariantsAtTheirLines) {
  Scene s;
  s.add(param(SetParamOp::Key::Dt, 0.1), {1, 1});
  ModifyWallOp modify;
  modify.id = 7;
  modify.xv = 1;
  s.add(modify, {2, 1});
  SelectorTerm clockwise;
  clockwise.kind = SelectorTerm::Kind::Quad;
  clockwise.qx = {0, 0, 1, 1};
  clockwise.qy = {0, 1, 1, 0};
  s.add(DeleteOp{Selector{{clockwise}}}, {3, 1});
  s.add(StopOp{}, {4, 1});
  s.add(RunOp{10}, {5, 1});
  std::vector<Issue> issues;
  EXPECT_FALSE(verifyScene(s, issues));
  const std::string text = messages(issues);
  EXPECT_NE(text.find("1: scene must begin with start, restore or load"), std::string::npos) << text;
  EXPECT_NE(text.find("2: wall 7 is used before it is created"), std::string::npos) << text;
  EXPECT_NE(text.find("3: range p4 is not counter-clockwise"), std::string::npos) << text;
  EXPECT_NE(text.find("5: op after stop"), std::string::npos) << text;
}

TEST(Verifier, RunNeedsATimeStep) {
  Scene s;
  s.add(StartSceneOp{}, {1, 1});
  s.add(RunOp{10}, {2, 1});
  std::vector<Issue> issues;
  EXPECT_FALSE(verifyScene(s, issues));
  EXPECT_EQ(messages(issues), "2: run before a time step is set (set dt or set frac)\n");
}

TEST(Analyses, PushScenePhasesHaveTheirFeatures) {
  Scene scene = pushScene();
  std::vector<Issue> issues;
  ASSERT_TRUE(analyse(scene, issues)) << messages(issues);
  ASSERT_EQ(scene.phases.size(), 3u);

  const FeatureSet &settle = scene.phases[0].features;
  EXPECT_TRUE(settle.hertz);
  EXPECT_FALSE(settle.linear);
  EXPECT_FALSE(settle.parallelBonds || settle.contactBonds);
  EXPECT_EQ(settle.walls, 3);
  EXPECT_FALSE(settle.movingWalls);
  EXPECT_FALSE(settle.friction); // FRIC 0 everywhere while settling
  EXPECT_TRUE(settle.gravity && settle.sphereMass && settle.damping);
  EXPECT_FALSE(settle.diskMass);
  EXPECT_TRUE(settle.printOutput && settle.psOutput && settle.vtkOutput);
  EXPECT_FALSE(settle.savOutput);
  EXPECT_EQ(scene.phases[0].dt.kind, TimeStep::Fixed);
  EXPECT_EQ(scene.phases[0].dt.value, 0.05);

  const FeatureSet &pushing = scene.phases[2].features;
  EXPECT_TRUE(pushing.parallelBonds);
  EXPECT_FALSE(pushing.contactBonds);
  EXPECT_TRUE(pushing.movingWalls && pushing.friction && pushing.savOutput);
  EXPECT_EQ(scene.features.str(),
            "hertz parallel-bonds walls=3 moving-walls gravity sphere-mass damping friction "
            "out:print out:ps out:vtk out:sav");
}

TEST(Analyses, PushSceneMaterialsAreUniform) {
  Scene scene = pushScene();
  std::vector<Issue> issues;
  ASSERT_TRUE(analyse(scene, issues)) << messages(issues);
  EXPECT_EQ(scene.phases[0].materials.str(),
            "density=2500 fric=0 damp=0.4 kn=unset ks=unset shear=2.9e+09 poiss=0.2 model=hertz");
  const MaterialTable &pushing = scene.phases[2].materials;
  EXPECT_EQ(pushing[MaterialParam::Fric].kind, ParamState::Uniform);
  EXPECT_EQ(pushing[MaterialParam::Fric].value, 0.3);
}

TEST(Analyses, PropOverTheGeneratedGroupKeepsMaterialsUniform) {
  Scene s = pushScene();
  s.ops.pop_back(); // continue after the push, as the manual's third script does
  s.add(GenerateOp{1000, {60, 80}, span(12000, 40000), span(4000, 6000), 0, s.group("sed")}, {588, 1});
  SetPropertiesOp sed;
  sed.density = 2.5e3;
  sed.fric = 0.3;
  sed.shear = 2.9e9;
  sed.poiss = 0.2;
  sed.damp = 0.4;
  sed.model = ContactModel::Hertz;
  sed.selector = groupOnly(s.group("sed"));
  s.add(sed, {601, 1});
  s.add(RunOp{2000}, {604, 1});
  SetPropertiesOp detachment;
  detachment.fric = 0.0;
  detachment.selector = yBand(0, 1000);
  s.add(detachment, {804, 1});
  s.add(RunOp{10}, {805, 1});
  s.add(StopOp{}, {806, 1});
  std::vector<Issue> issues;
  ASSERT_TRUE(analyse(s, issues)) << messages(issues);
  ASSERT_EQ(s.phases.size(), 5u);
  EXPECT_EQ(s.phases[3].materials[MaterialParam::Fric].kind, ParamState::Uniform);
  EXPECT_EQ(s.phases[3].materials[MaterialParam::Density].kind, ParamState::Uniform);
  EXPECT_EQ(s.phases[4].materials[MaterialParam::Fric].kind, ParamState::Varying);
  EXPECT_EQ(s.phases[4].materials[MaterialParam::Density].kind, ParamState::Uniform);
}

/// A script through the parser, the checker and buildScene, analysed.
struct Built {
  SourceManager sm;
  DiagnosticsEngine diags;
  CheckedProgram checked;
  Scene scene;
  std::vector<Issue> issues;
  explicit Built(std::string text) {
    FileId file = sm.addBuffer("t.py", std::move(text));
    CheckOptions options;
    options.baseDirectory = VBOX_EXAMPLES_DIR;
    checked = checkProgram(parseBuffer(sm, file, diags), sm, diags, options);
    if (!checked.ok)
      return;
    scene = buildScene(checked, sm, "t.py");
    analysed = analyse(scene, issues);
  }
  bool analysed = false;
};

/// examples/push.py, the manual's push scene, with `SET disk` and `SET DT` replaced.
std::string pushText(const std::string &disk, const std::string &dt) {
  std::ifstream in(VBOX_EXAMPLES_DIR "/push.py");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto replace = [&text](const std::string &from, const std::string &to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos)
      text.replace(at, from.size(), to);
  };
  replace("SET disk off", "SET disk " + disk);
  replace("SET DT 5e-2", "SET DT " + dt);
  return text;
}

TEST(Analyses, StabilityIsTheCheckersEstimate) {
  Built spheres(pushText("off", "5e-2"));
  ASSERT_TRUE(spheres.analysed) << messages(spheres.issues);
  ASSERT_EQ(spheres.scene.phases.size(), 3u);
  const StabilitySummary &settle = spheres.scene.phases[0].stability;
  const stability::SceneEstimate &checked = *spheres.checked.facts.phases[0].estimate;
  ASSERT_TRUE(settle.estimated) << settle.reason;
  EXPECT_EQ(settle.critical, checked.critical);
  EXPECT_EQ(settle.safeStep, checked.safeStep);
  EXPECT_EQ(settle.reason, checked.reason);
  EXPECT_GT(settle.critical, 0.05);
  EXPECT_EQ(settle.dt, 0.05);
  EXPECT_EQ(settle.verdict, StabilitySummary::Stable) << printScene(spheres.scene);
  EXPECT_TRUE(settle.walls.empty()); // wall 1 is still at rest
  // The push: wall 1 advances 2 m/s · 0.05 s = 0.1 m per step against the 60 m radius.
  const StabilitySummary &pushing = spheres.scene.phases[2].stability;
  ASSERT_EQ(pushing.walls.size(), 1u);
  EXPECT_EQ(pushing.walls[0].wall, 1);
  EXPECT_DOUBLE_EQ(pushing.walls[0].travelPerStep, 0.1);
  EXPECT_EQ(pushing.walls[0].minRadius, 60.0);
  EXPECT_EQ(pushing.walls[0].verdict, WallSpeedCheck::Stable);

  // Disc masses are 80x lighter: a third of the limit at most (DT 0.005 s passes the check).
  Built disks(pushText("on", "5e-3"));
  ASSERT_TRUE(disks.analysed) << messages(disks.issues);
  EXPECT_LT(disks.scene.phases[0].stability.critical, settle.critical / 3);
  EXPECT_EQ(disks.scene.phases[0].stability.critical, disks.checked.facts.phases[0].estimate->critical);
}

TEST(Analyses, StabilityAfterRestoreIsThePacksEstimate) {
  // examples/0000046000.sav: settled 60 and 80 m Hertz discs, DAMP 0.4, DT 0.01 s; its real
  // contacts (stability::estimatePack) limit the step to 0.049.. s
  // (tests/lit/diag/restore-time-step.vbox).
  Built restored("RES 0000046000.sav\nCYC 10\nSTOP\n");
  ASSERT_TRUE(restored.analysed) << messages(restored.issues);
  const StabilitySummary &s = restored.scene.phases[0].stability;
  ASSERT_TRUE(s.estimated) << s.reason;
  EXPECT_EQ(s.critical, restored.checked.facts.phases[0].estimate->critical);
  EXPECT_GE(s.critical, 0.049);
  EXPECT_LT(s.critical, 0.050);
  EXPECT_NE(s.reason.find("of the starting pack"), std::string::npos) << s.reason;
  EXPECT_EQ(s.dt, 0.01); // the checkpoint's
  EXPECT_EQ(s.verdict, StabilitySummary::Stable);
}

TEST(Analyses, RestoredStateIsTheCheckpointsWhenRead) {
  // examples/0000046000.sav as vboxc reads it at compile time: Hertz discs of one material,
  // walls 0-2 at rest, no bond, no FIX, gravity (0, -9.8).
  Built restored("RES 0000046000.sav\nCYC 10\nSTOP\n");
  ASSERT_TRUE(restored.analysed) << messages(restored.issues);
  const auto *op = restored.scene.ops[0].as<RestoreOp>();
  ASSERT_TRUE(op && op->state);
  EXPECT_EQ(op->state->particles, 55u);
  const Phase &p = restored.scene.phases[0];
  const FeatureSet &f = p.features;
  EXPECT_TRUE(f.restored && f.hertz && f.gravity && f.diskMass && f.damping);
  EXPECT_FALSE(f.linear || f.parallelBonds || f.contactBonds || f.fixedParticles || f.movingWalls || f.sphereMass);
  EXPECT_EQ(f.walls, 3);
  EXPECT_TRUE(p.gravityKnown);
  EXPECT_EQ(p.gx, 0.0);
  EXPECT_EQ(p.gy, -9.8);
  const std::pair<MaterialParam, double> uniform[] = {
      {MaterialParam::Density, 2500}, {MaterialParam::Fric, 0},      {MaterialParam::Damp, 0.4},
      {MaterialParam::Kn, 0},         {MaterialParam::Shear, 2.9e9}, {MaterialParam::Poiss, 0.2},
      {MaterialParam::Model, 1}};
  for (const auto &[param, value] : uniform) {
    EXPECT_EQ(p.materials[param].kind, ParamState::Uniform) << materialParamName(param);
    EXPECT_EQ(p.materials[param].value, value) << materialParamName(param);
  }
}

TEST(Analyses, RestoredStateMayHoldEverything) {
  Scene s;
  s.add(RestoreOp{"0000046000.sav"}, {524, 1});
  s.add(RunOp{100}, {530, 1});
  s.add(StopOp{}, {543, 1});
  std::vector<Issue> issues;
  ASSERT_TRUE(analyse(s, issues)) << messages(issues);
  const FeatureSet &f = s.phases[0].features;
  EXPECT_TRUE(f.restored && f.hertz && f.linear && f.parallelBonds && f.contactBonds);
  EXPECT_EQ(f.walls, -1);
  EXPECT_FALSE(s.phases[0].gravityKnown);
  EXPECT_EQ(s.phases[0].materials[MaterialParam::Density].kind, ParamState::Varying);
  EXPECT_FALSE(s.phases[0].stability.estimated); // built by hand, not by the checker
}

TEST(Printer, PrintsOpsSelectorsAndAnalyses) {
  Scene scene = pushScene();
  std::vector<Issue> issues;
  ASSERT_TRUE(analyse(scene, issues));
  const std::string text = printScene(scene);
  EXPECT_NE(text.find("scene \"push.py\"\ngroup 0 \"ball_rand\"\n  start  # line 206\n"),
            std::string::npos) << text;
  EXPECT_NE(text.find("  generate num 100000 rad (60 80) x [10, 40000) y [10, 10000) colour 5 "
                      "group ball_rand  # line 216\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  prop colour 1 range y [500, 1000)  # line 250\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  run.wall wall 1 xmove 10000 ymove 0 save 2000 print 1000 ps 1000 vtk 1000"
                      "  # line 266\n"), std::string::npos) << text;
  EXPECT_NE(text.find("phase 0: run 5000 steps, dt 0.05  # line 237\n"
                      "  features: hertz walls=3 gravity sphere-mass damping out:print out:ps out:vtk\n"),
            std::string::npos) << text;
}

} // namespace
} // namespace vbox::ir
