// V6 friction (PHYSICS.md §4, §3.4, §12): sliding to rest with spin fixed, sliding into rolling
// for disks and spheres, and the incline table (gravity tilted against a level floor).
#include "TestScenes.h"

#include <cmath>

namespace vbox::test {
namespace {

constexpr double kR = 0.5, kG = 9.8, kMu = 0.3;

// A ball resting on a long floor at its static overlap mg/K (K = 5e8 N/m). The shear spring
// oscillates after stick; velocities are therefore measured from displacements over long
// windows, where the oscillation averages out.
struct FloorScene {
  World w;
  uint64_t ball = 0;
  FloorScene(bool disk, bool fixSpin, double thetaDeg) {
    EXPECT_EQ(w.setDisk(disk), Status::Ok);
    EXPECT_EQ(w.createWall(0, -100.0, 0.0, 100.0, 0.0, 1e9, 1e9, kMu), Status::Ok);
    double th = thetaDeg * 3.14159265358979323846 / 180.0;
    EXPECT_EQ(w.setGravity(kG * std::sin(th), -kG * std::cos(th)), Status::Ok);
    ball = addBall(w, 0.0, kR, kR, linear(2500.0, 1e9, 1e9, kMu));
    double m = w.particles().mass[at(w, ball)];
    double overlap = m * kG * std::cos(th) / 5e8;
    w.particles().y[at(w, ball)] = kR - overlap;
    if (fixSpin)
      EXPECT_EQ(w.fix(only(w, ball), VBOX_FIX_SPIN), Status::Ok);
    EXPECT_EQ(w.setTimeStep(1e-5), Status::Ok);
  }
  double vx() const { return w.particles().vx[at(w, ball)]; }
  double x() const { return w.particles().x[at(w, ball)]; }
};

TEST(Friction, SlideToRestWithSpinFixedV6) {
  FloorScene s(true, true, 0.0);
  ASSERT_EQ(s.w.setVelocity(only(s.w, s.ball), 1u, 1.0, 0.0, 0.0), Status::Ok);
  uint64_t k = 0;
  while (s.vx() > 0.0 && k < 100000) {
    ASSERT_EQ(s.w.cycle(1), Status::Ok);
    ++k;
  }
  EXPECT_NEAR(k * 1e-5, 0.340136, 0.340136 * 0.01);
  EXPECT_NEAR(s.x(), 0.170068, 0.170068 * 0.01);
}

void slideIntoRolling(bool disk, double tRoll, double vRoll) {
  FloorScene s(disk, false, 0.0);
  ASSERT_EQ(s.w.setVelocity(only(s.w, s.ball), 1u, 1.0, 0.0, 0.0), Status::Ok);
  // Rolling starts when the contact point stops slipping: v = -omega R.
  uint64_t k = 0;
  const ParticleStore &p = s.w.particles();
  while (s.vx() + p.spin[at(s.w, s.ball)] * kR > 1e-3 && k < 100000) {
    ASSERT_EQ(s.w.cycle(1), Status::Ok);
    ++k;
  }
  EXPECT_NEAR(k * 1e-5, tRoll, tRoll * 0.01);
  ASSERT_EQ(s.w.cycle(20000), Status::Ok);
  double x0 = s.x();
  ASSERT_EQ(s.w.cycle(50000), Status::Ok);
  EXPECT_NEAR((s.x() - x0) / 0.5, vRoll, vRoll * 0.01);
}

TEST(Friction, DiskSlidesIntoRollingV6) { slideIntoRolling(true, 0.113379, 0.666667); }
TEST(Friction, SphereSlidesIntoRollingV6) { slideIntoRolling(false, 0.097182, 0.714286); }

// Acceleration along the floor from positions at t = 0.1, 0.3 and 0.5 s.
double inclineAcceleration(bool disk, bool fixSpin, double thetaDeg) {
  FloorScene s(disk, fixSpin, thetaDeg);
  EXPECT_EQ(s.w.cycle(10000), Status::Ok);
  double x1 = s.x();
  EXPECT_EQ(s.w.cycle(20000), Status::Ok);
  double x2 = s.x();
  EXPECT_EQ(s.w.cycle(20000), Status::Ok);
  return (s.x() - 2.0 * x2 + x1) / (0.2 * 0.2);
}

TEST(Friction, InclineSlidingSpinFixedV6) {
  EXPECT_NEAR(inclineAcceleration(true, true, 10.0), 0.0, 0.01);
  EXPECT_NEAR(inclineAcceleration(true, true, 30.0), 2.353885, 2.353885 * 0.01);
  EXPECT_NEAR(inclineAcceleration(true, true, 45.0), 4.850753, 4.850753 * 0.01);
}

TEST(Friction, InclineRollingDiskV6) {
  EXPECT_NEAR(inclineAcceleration(true, false, 10.0), 1.134501, 1.134501 * 0.01);
  EXPECT_NEAR(inclineAcceleration(true, false, 30.0), 3.266667, 3.266667 * 0.01);
  EXPECT_NEAR(inclineAcceleration(true, false, 45.0), 4.850753, 4.850753 * 0.01); // slips
}

TEST(Friction, InclineRollingSphereV6) {
  EXPECT_NEAR(inclineAcceleration(false, false, 10.0), 1.215537, 1.215537 * 0.01);
  EXPECT_NEAR(inclineAcceleration(false, false, 30.0), 3.500000, 3.5 * 0.01);
  EXPECT_NEAR(inclineAcceleration(false, false, 45.0), 4.949747, 4.949747 * 0.01);
}

} // namespace
} // namespace vbox::test
