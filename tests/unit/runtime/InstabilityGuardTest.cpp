// The instability guard (PHYSICS.md §9, docs/physics.md "Instability guard"): numerical trouble
// stops the run with its message and the last good state; physically deep contacts are
// counted, warned once and reported, not stopped.
#include "TestScenes.h"

#include "integrate/InstabilityGuard.h"
#include "stability/CriticalTimeStep.h"

#include <cmath>

namespace vbox::test {
namespace {

TEST(InstabilityGuard, JudgesDeepContacts) {
  // overlap/R, closing/R per step, DT, guaranteed step of the particles involved.
  EXPECT_EQ(judgeDeepContact({0.45, 0.3, 0.05, 0.01}), DeepVerdict::NotDeep);
  EXPECT_EQ(judgeDeepContact({0.6, 0.17, 0.05, 0.09}), DeepVerdict::Physical);
  EXPECT_EQ(judgeDeepContact({0.6, 0.17, 0.05, 0.04}), DeepVerdict::StepTooLarge);
  // Closing slowly: a loaded pile, whatever DT (the energy-growth stop covers a slow drift).
  EXPECT_EQ(judgeDeepContact({0.6, 1e-4, 0.05, 0.04}), DeepVerdict::Physical);
  EXPECT_EQ(judgeDeepContact({1.0, 0.0, 0.05, 0.09}), DeepVerdict::CentresCrossing);
  // One more step at this closing speed takes the centre to the other body.
  EXPECT_EQ(judgeDeepContact({0.8, 0.25, 0.05, 0.09}), DeepVerdict::CentresCrossing);
  EXPECT_EQ(judgeDeepContact({0.8, -0.25, 0.05, 0.09}), DeepVerdict::Physical);
}

TEST(InstabilityGuard, CountsDistinctContactsAndTheDeepest) {
  DeepOverlapLog log;
  EXPECT_TRUE(log.recordPhysical(7, 3, 0.5));
  EXPECT_FALSE(log.recordPhysical(3, 7, 0.7)); // the same pair, either order
  EXPECT_FALSE(log.recordPhysical(7, DeepOverlapLog::kWallKey - 1, 0.6));
  log.observeDepth(0.55, 10, 3);
  log.observeDepth(0.62, 12, 7);
  log.observeDepth(0.58, 13, 3);
  const DeepOverlapReport &r = log.report();
  EXPECT_EQ(r.contacts, 2u);
  EXPECT_DOUBLE_EQ(r.deepestRatio, 0.62);
  EXPECT_EQ(r.deepestStep, 12u);
  EXPECT_EQ(r.deepestId, 7u);
  EXPECT_DOUBLE_EQ(r.largestStepRatio, 0.7);
  EXPECT_EQ(deepOverlapSummary(r),
            "2 contacts past R/2, deepest 0.62 R at step 12 (particle id 7), DT at most 0.70 of "
            "their guaranteed step");
  EXPECT_EQ(deepOverlapSummary(DeepOverlapReport{}), "");
}

TEST(InstabilityGuard, StopsATooLargeTimeStep) {
  World w;
  boxOfBalls(w, linear(2500.0, 1e7, 1e7), 12, 8);
  // sqrt(m/K) = 0.02 s; DT = 0.1 s is far past the stability limit 2 sqrt(m*/K).
  ASSERT_EQ(w.setTimeStep(0.1), Status::Ok);
  bool hooked = false;
  w.setInstabilityHook([&](World &) { hooked = true; });
  EXPECT_EQ(w.cycle(2000), Status::Instability);
  EXPECT_TRUE(hooked);
  EXPECT_NE(w.lastError().find("instability at step"), std::string::npos) << w.lastError();
  EXPECT_NE(w.lastError().find("particle id"), std::string::npos);
  EXPECT_NE(w.lastError().find("critical time step"), std::string::npos);
  EXPECT_NE(w.lastError().find("DT exceeds it"), std::string::npos) << w.lastError();
  EXPECT_LT(w.step(), 40u) << w.lastError(); // within a few steps of the first bad value
  // The state handed to the hook is a good one: finite everywhere.
  for (double y : w.particles().y)
    EXPECT_TRUE(std::isfinite(y));
}

// Two of the manual's 60 m Hertz spheres squeezed slowly between a fixed and a moving wall
// (0.5 m/s, damped), as the bonded push loads its base: the overlap passes R/2 while closing
// by about 2e-4 R per step. That is a loaded pile, not an instability: the run goes on and the
// ledger balances. Nothing closes fast, so the guard does not even track it.
TEST(InstabilityGuard, SlowlySqueezedHertzPairPassesHalfTheRadius) {
  World w;
  ASSERT_EQ(w.setDisk(false), Status::Ok);
  ASSERT_EQ(w.createWall(0, 0.0, 1000.0, 0.0, -1000.0, 0.0, 0.0, 0.0), Status::Ok);
  ASSERT_EQ(w.createWall(1, 240.0, -1000.0, 240.0, 1000.0, 0.0, 0.0, 0.0), Status::Ok);
  Material m = hertz(2500.0, 2.9e9, 0.2, 0.3, 0.7);
  uint64_t a = addBall(w, 60.0, 0.0, 60.0, m);
  uint64_t b = addBall(w, 180.0, 0.0, 60.0, m);
  ASSERT_EQ(w.setWallVelocity(1, -0.5, 0.0), Status::Ok);
  ASSERT_EQ(w.setTimeStep(0.05), Status::Ok);
  ASSERT_EQ(w.cycle(4000), Status::Ok) << w.lastError();
  const ParticleStore &p = w.particles();
  double overlap = 120.0 - (p.x[at(w, b)] - p.x[at(w, a)]);
  EXPECT_GT(overlap, 0.55 * 60.0);
  EXPECT_LT(std::fabs(w.ledger().relativeResidual()), 1e-3);
  EXPECT_EQ(w.deepOverlaps().contacts, 0u);
}

// A 60 m Hertz sphere (sphere mass) hitting a wall head-on at speed v, undamped, DT 0.05 s.
struct WallImpact {
  Status status;
  std::string error;
  DeepOverlapReport deep;
  std::vector<std::string> warnings;
  double vxAfter;
};

WallImpact wallImpact(double speed) {
  World w;
  EXPECT_EQ(w.setDisk(false), Status::Ok);
  EXPECT_EQ(w.createWall(0, 0.0, 1000.0, 0.0, -1000.0, 0.0, 0.0, 0.0), Status::Ok);
  uint64_t a = addBall(w, 100.0, 0.0, 60.0, hertz(2500.0, 2.9e9, 0.2));
  EXPECT_EQ(w.setVelocity(only(w, a), 1u, -speed, 0.0, 0.0), Status::Ok);
  EXPECT_EQ(w.setTimeStep(0.05), Status::Ok);
  WallImpact r;
  w.setWarningHook([&](const std::string &m) { r.warnings.push_back(m); });
  r.status = w.cycle(100);
  r.error = w.lastError();
  r.deep = w.deepOverlaps();
  r.vxAfter = w.particles().vx[at(w, a)];
  return r;
}

// At 400 m/s the ball closes 20 m = R/3 per step and overlaps 0.82 R at the turning point
// (Hertz: 1/2 m v^2 = 2/5 h_n U^2.5): physically deep but resolved in about 7 steps, with DT
// at 0.4 of the ball's guaranteed step at that stiffness. Counted, warned once, not stopped;
// the undamped ball rebounds at its impact speed.
TEST(InstabilityGuard, ViolentHertzImpactIsCountedNotStopped) {
  WallImpact r = wallImpact(400.0);
  ASSERT_EQ(r.status, Status::Ok) << r.error;
  stability::HertzContact c = stability::hertzBallWall(60.0, 2.9e9, 0.2);
  double mass = 4.0 / 3.0 * M_PI * 60.0 * 60.0 * 60.0 * 2500.0;
  double uMax = std::pow(5.0 * mass * 400.0 * 400.0 / (4.0 * c.hn), 0.4);
  EXPECT_NEAR(uMax / 60.0, 0.822, 0.001);
  EXPECT_EQ(r.deep.contacts, 1u);
  EXPECT_NEAR(r.deep.deepestRatio, uMax / 60.0, 0.03 * uMax / 60.0); // leapfrog at 7 steps
  EXPECT_GT(r.deep.largestStepRatio, 0.2);
  EXPECT_LT(r.deep.largestStepRatio, 1.0);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("physically deep contact"), std::string::npos) << r.warnings[0];
  EXPECT_NEAR(r.vxAfter, 400.0, 4.0);
}

// At 1000 m/s the Hertz turning point would lie at 1.7 R: within a step the ball's centre
// reaches the one-sided wall's line, after which it would pass through. The guard stops it
// the step before.
TEST(InstabilityGuard, StopsAContactWhoseCentreReachesTheOtherBody) {
  WallImpact r = wallImpact(1000.0);
  EXPECT_EQ(r.status, Status::Instability);
  EXPECT_NE(r.error.find("overlap exceeds half the smaller radius"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("its centre reaches the other body within a step"), std::string::npos)
      << r.error;
}

} // namespace
} // namespace vbox::test
