// V3/V4 Hertz-Mindlin: the law's constants, ball-ball impact, ball-wall options A and B
// (PHYSICS.md §5, §12).
#include "TestScenes.h"

#include "contact/HertzMindlin.h"

#include <cmath>

namespace vbox::test {
namespace {

constexpr double kG = 2.9e9, kNu = 0.2, kRho = 2500.0;

double hn(double rTilde) { // F_n / U^1.5
  return hertzMindlin(kG, kNu, rTilde, 1.0).fn;
}

TEST(HertzMindlin, NormalConstantV3) {
  EXPECT_NEAR(hn(hertzRadiusBallBall(70.0, 70.0, 1.0 / 140.0)), 2.859439e10, 2.859439e10 * 1e-6);
  EXPECT_NEAR(hn(hertzRadiusBallBall(60.0, 80.0, 1.0 / 140.0)), 2.830110e10, 2.830110e10 * 1e-6);
  // Equal to classical Hertz 4/3 E* sqrt(R*), E* = G/(1-nu), R* = R~/2.
  EXPECT_NEAR(hn(70.0) / (4.0 / 3.0 * kG / (1.0 - kNu) * std::sqrt(35.0)), 1.0, 1e-12);
  // U^1.5 scaling from the single square root.
  EXPECT_NEAR(hertzMindlin(kG, kNu, 70.0, 0.25).fn, hn(70.0) * 0.125, hn(70.0) * 1e-15);
}

TEST(HertzMindlin, ShearStiffnessAtHalfPeakForceV3) {
  // F_n = F_max / 2, overlap U = (F/h_n)^{2/3}; k_s = 2(3G^2(1-nu)R~)^{1/3}/(2-nu) F^{1/3}.
  double f = 1.427151e10 / 2.0;
  double u = std::pow(f / hn(70.0), 2.0 / 3.0);
  ContactStiffness c = hertzMindlin(kG, kNu, 70.0, u);
  EXPECT_NEAR(c.fn, f, f * 1e-12);
  EXPECT_NEAR(c.ks, 2.400339e10, 2.400339e10 * 1e-6);
  double pfc = 2.0 * std::cbrt(3.0 * kG * kG * (1.0 - kNu) * 70.0) / (2.0 - kNu) * std::cbrt(f);
  EXPECT_NEAR(c.ks / pfc, 1.0, 1e-12);
}

struct Impact {
  double maxOverlap = 0.0, maxForce = 0.0, contactTime = 0.0, rebound = 0.0;
};

Impact ballBall(double dt) {
  World w;
  EXPECT_EQ(w.setDisk(false), Status::Ok);
  Material m = hertz(kRho, kG, kNu);
  uint64_t a = addBall(w, -70.0, 0.0, 70.0, m);
  uint64_t b = addBall(w, 70.0, 0.0, 70.0, m);
  EXPECT_EQ(w.setVelocity(only(w, a), 1u, 1.0, 0.0, 0.0), Status::Ok);
  EXPECT_EQ(w.setVelocity(only(w, b), 1u, -1.0, 0.0, 0.0), Status::Ok);
  EXPECT_EQ(w.setTimeStep(dt), Status::Ok);
  Impact r;
  uint64_t steps = 0;
  for (int k = 0; k < 100000; ++k) {
    EXPECT_EQ(w.cycle(1), Status::Ok);
    const ParticleStore &p = w.particles();
    double overlap = 140.0 - (p.x[at(w, b)] - p.x[at(w, a)]);
    if (overlap > 0.0) {
      ++steps;
      r.maxOverlap = std::fmax(r.maxOverlap, overlap);
      r.maxForce = std::fmax(r.maxForce, std::fabs(p.fx[at(w, b)]));
    } else if (steps > 0) {
      break;
    }
  }
  r.contactTime = steps * dt;
  r.rebound = w.particles().vx[at(w, b)] - w.particles().vx[at(w, a)];
  return r;
}

TEST(HertzMindlin, BallBallImpactV3) {
  Impact r = ballBall(1e-4);
  EXPECT_NEAR(r.maxOverlap, 0.629206, 0.629206 * 1e-5);
  EXPECT_NEAR(r.maxForce, 1.427151e10, 1.427151e10 * 1e-5);
  EXPECT_NEAR(r.contactTime, 0.925963, 2e-4);
  EXPECT_NEAR(r.rebound, 2.0, 2.0 * 1e-6);
}

Impact ballWall(unsigned mode, double v, double dt) {
  World w;
  EXPECT_EQ(w.setDisk(false), Status::Ok);
  EXPECT_EQ(w.setHertzWallMode(mode), Status::Ok);
  EXPECT_EQ(w.createWall(0, -1000.0, 0.0, 1000.0, 0.0, 1.0, 1.0, 0.0), Status::Ok);
  uint64_t b = addBall(w, 0.0, 70.0, 70.0, hertz(kRho, kG, kNu));
  EXPECT_EQ(w.setVelocity(only(w, b), 2u, 0.0, -v, 0.0), Status::Ok);
  EXPECT_EQ(w.setTimeStep(dt), Status::Ok);
  Impact r;
  uint64_t steps = 0;
  for (int k = 0; k < 100000; ++k) {
    EXPECT_EQ(w.cycle(1), Status::Ok);
    double overlap = 70.0 - w.particles().y[at(w, b)];
    if (overlap > 0.0) {
      ++steps;
      r.maxOverlap = std::fmax(r.maxOverlap, overlap);
      r.maxForce = std::fmax(r.maxForce, std::fabs(w.particles().fy[at(w, b)]));
    } else if (steps > 0) {
      break;
    }
  }
  r.contactTime = steps * dt;
  r.rebound = w.particles().vy[at(w, b)];
  return r;
}

TEST(HertzMindlin, BallWallImpactOptionAV4) {
  Impact r = ballWall(VBOX_HERTZ_WALL_A, 1.0, 1e-4);
  EXPECT_NEAR(r.maxOverlap, 0.476849, 0.476849 * 1e-5);
  EXPECT_NEAR(r.maxForce, 9.415686e9, 9.415686e9 * 1e-5);
  EXPECT_NEAR(r.contactTime, 1.403498, 2e-4);
  EXPECT_NEAR(r.rebound, 1.0, 1e-6);
}

TEST(HertzMindlin, BallWallImpactOptionBV4) {
  Impact r = ballWall(VBOX_HERTZ_WALL_B, 1.0, 1e-4);
  EXPECT_NEAR(r.maxOverlap, 0.314603, 0.314603 * 1e-5);
  EXPECT_NEAR(r.maxForce, 1.427151e10, 1.427151e10 * 1e-5);
  EXPECT_NEAR(r.contactTime, 0.925963, 2e-4);
}

double staticOverlap(unsigned mode) {
  World w;
  EXPECT_EQ(w.setDisk(false), Status::Ok);
  EXPECT_EQ(w.setHertzWallMode(mode), Status::Ok);
  EXPECT_EQ(w.createWall(0, -1000.0, 0.0, 1000.0, 0.0, 1.0, 1.0, 0.0), Status::Ok);
  uint64_t b = addBall(w, 0.0, 70.0, 70.0, hertz(kRho, kG, kNu, 0.0, 0.7));
  EXPECT_EQ(w.setGravity(0.0, -9.8), Status::Ok);
  EXPECT_EQ(w.setTimeStep(0.05), Status::Ok);
  EXPECT_EQ(w.cycle(4000), Status::Ok);
  EXPECT_NEAR(w.particles().fy[at(w, b)], 0.0, 3.52e10 * 1e-6); // weight balanced
  return 70.0 - w.particles().y[at(w, b)];
}

TEST(HertzMindlin, StaticOverlapOnWallV4) {
  EXPECT_NEAR(staticOverlap(VBOX_HERTZ_WALL_A), 1.148626, 1.148626 * 1e-6);
  EXPECT_NEAR(staticOverlap(VBOX_HERTZ_WALL_B), 0.574313, 0.574313 * 1e-6);
}

} // namespace
} // namespace vbox::test
