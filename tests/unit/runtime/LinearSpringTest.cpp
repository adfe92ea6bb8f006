// V2 linear normal impact, ball-ball and ball-wall, and the static overlap (PHYSICS.md §4, §12).
#include "TestScenes.h"

#include "contact/LinearSpring.h"

#include <cmath>

namespace vbox::test {
namespace {

struct ImpactResult {
  double contactTime = 0.0, maxOverlap = 0.0, maxForce = 0.0, rebound = 0.0;
};

// Two disks R = 0.5, rho = 2500, kn = ks = 1e4, approaching at +-v.
ImpactResult ballBallImpact(double dt, double v) {
  World w;
  Material m = linear(2500.0, 1e4, 1e4);
  uint64_t a = addBall(w, -0.5, 0.0, 0.5, m);
  uint64_t b = addBall(w, 0.5, 0.0, 0.5, m);
  EXPECT_EQ(w.setVelocity(only(w, a), 1u, v, 0.0, 0.0), Status::Ok);
  EXPECT_EQ(w.setVelocity(only(w, b), 1u, -v, 0.0, 0.0), Status::Ok);
  EXPECT_EQ(w.setTimeStep(dt), Status::Ok);
  ImpactResult r;
  uint64_t steps = 0;
  bool started = false;
  for (int k = 0; k < 10000000; ++k) {
    EXPECT_EQ(w.cycle(1), Status::Ok);
    const ParticleStore &p = w.particles();
    double overlap = 1.0 - (p.x[at(w, b)] - p.x[at(w, a)]);
    if (overlap > 0.0) {
      started = true;
      ++steps;
      r.maxOverlap = std::fmax(r.maxOverlap, overlap);
      r.maxForce = std::fmax(r.maxForce, std::fabs(p.fx[at(w, b)]));
    } else if (started) {
      break;
    }
  }
  r.contactTime = steps * dt;
  r.rebound = w.particles().vx[at(w, b)] - w.particles().vx[at(w, a)];
  return r;
}

TEST(LinearSpring, SeriesStiffness) {
  EXPECT_DOUBLE_EQ(seriesStiffness(1e4, 1e4), 5e3);
  EXPECT_DOUBLE_EQ(seriesStiffness(0.0, 0.0), 0.0);
}

TEST(LinearSpring, BallBallImpactV2) {
  ImpactResult r = ballBallImpact(1e-4, 0.1);
  EXPECT_NEAR(r.contactTime, 1.392082, 2e-4);
  EXPECT_NEAR(r.maxOverlap, 0.088623, 0.088623 * 1e-4);
  EXPECT_NEAR(r.maxForce, 443.1135, 443.1135 * 1e-4);
  EXPECT_NEAR(r.rebound, 0.2, 0.2 * 1e-4);
}

TEST(LinearSpring, BallBallImpactCoarseStepV2) {
  // Leapfrog references of PHYSICS V2 at 14 and 28 steps per contact.
  ImpactResult r = ballBallImpact(0.05, 0.1);
  EXPECT_NEAR(r.maxOverlap, 0.088760, 0.088760 * 1e-5);
  EXPECT_NEAR(r.rebound, 0.200183, 0.200183 * 1e-5);
  r = ballBallImpact(0.1, 0.1);
  EXPECT_NEAR(r.maxOverlap, 0.089186, 0.089186 * 1e-5);
  EXPECT_NEAR(r.rebound, 0.200498, 0.200498 * 1e-5);
}

TEST(LinearSpring, BallWallImpactV2) {
  World w;
  ASSERT_EQ(w.createWall(0, -10.0, 0.0, 10.0, 0.0, 1e4, 1e4, 0.0), Status::Ok);
  uint64_t b = addBall(w, 0.0, 0.5, 0.5, linear(2500.0, 1e4, 1e4));
  ASSERT_EQ(w.setVelocity(only(w, b), 2u, 0.0, -0.1, 0.0), Status::Ok);
  ASSERT_EQ(w.setTimeStep(1e-4), Status::Ok);
  double maxOverlap = 0.0;
  uint64_t steps = 0;
  for (int k = 0; k < 40000; ++k) {
    ASSERT_EQ(w.cycle(1), Status::Ok);
    double overlap = 0.5 - w.particles().y[at(w, b)];
    if (overlap > 0.0) {
      ++steps;
      maxOverlap = std::fmax(maxOverlap, overlap);
    } else if (steps > 0) {
      break;
    }
  }
  EXPECT_NEAR(steps * 1e-4, 1.968701, 2e-4);
  EXPECT_NEAR(maxOverlap, 0.062666, 0.062666 * 1e-4);
  EXPECT_NEAR(w.particles().vy[at(w, b)], 0.1, 1e-5);
}

TEST(LinearSpring, StaticOverlapOnWallV2) {
  World w;
  ASSERT_EQ(w.createWall(0, -10.0, 0.0, 10.0, 0.0, 1e7, 1e7, 0.0), Status::Ok);
  uint64_t b = addBall(w, 0.0, 0.5, 0.5, linear(2500.0, 1e7, 1e7, 0.0, 0.7));
  ASSERT_EQ(w.setGravity(0.0, -9.8), Status::Ok);
  ASSERT_EQ(w.setTimeStep(1e-4), Status::Ok);
  ASSERT_EQ(w.cycle(20000), Status::Ok);
  EXPECT_NEAR(0.5 - w.particles().y[at(w, b)], 3.848451e-3, 3.848451e-3 * 1e-5);
}

TEST(LinearSpring, SetFracUsesTheCriticalStep) {
  World w;
  ASSERT_EQ(w.createWall(0, -10.0, 0.0, 10.0, 0.0, 1e7, 1e7, 0.0), Status::Ok);
  uint64_t b = addBall(w, 0.0, 0.5, 0.5, linear(2500.0, 1e7, 1e7, 0.0, 0.7));
  ASSERT_EQ(w.setGravity(0.0, -9.8), Status::Ok);
  ASSERT_EQ(w.setTimeFraction(0.5), Status::Ok);
  // Frictionless, so the shear spring slips at zero force and adds no stiffness: k_tran = K_n
  // = 5e6 against the wall; sqrt(m / k_tran) = 0.0198166 s.
  double m = w.particles().mass[at(w, b)];
  EXPECT_NEAR(w.criticalTimeStep(), std::sqrt(m / 5e6), 1e-12);
  ASSERT_EQ(w.cycle(10000), Status::Ok) << w.lastError();
  EXPECT_NEAR(w.params().dt, 0.5 * std::sqrt(m / 5e6), 1e-4);
  EXPECT_NEAR(0.5 - w.particles().y[at(w, b)], 3.848451e-3, 3.848451e-3 * 1e-5);
}

TEST(LinearSpring, SetFracKeepsAFastWallWithinATenthOfTheSmallestRadiusPerStep) {
  World w;
  ASSERT_EQ(w.createWall(0, -10.0, 0.0, 10.0, 0.0, 1e7, 1e7, 0.0), Status::Ok);
  // A pusher far to the left, moving right at 100 m/s: without the cap SET FRAC 0.5 would take
  // 0.0099 s, in which it advances 0.99 m, twice the ball's radius.
  ASSERT_EQ(w.createWall(1, -1000.0, 10.0, -1000.0, 0.0, 1e7, 1e7, 0.0), Status::Ok);
  ASSERT_EQ(w.setWallVelocity(1, 100.0, 0.0), Status::Ok);
  addBall(w, 0.0, 0.5, 0.5, linear(2500.0, 1e7, 1e7, 0.0, 0.7));
  ASSERT_EQ(w.setGravity(0.0, -9.8), Status::Ok);
  ASSERT_EQ(w.setTimeFraction(0.5), Status::Ok);
  EXPECT_DOUBLE_EQ(w.movingWallTimeStep(), 0.1 * 0.5 / 100.0);
  ASSERT_EQ(w.cycle(10), Status::Ok) << w.lastError();
  EXPECT_DOUBLE_EQ(w.params().dt, 5e-4);
}

} // namespace
} // namespace vbox::test
