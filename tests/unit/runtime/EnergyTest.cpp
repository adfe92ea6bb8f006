// Energy ledger (ARCHITECTURE.md §5, PHYSICS.md §10): conservation without damping and
// friction, dissipation booked when they act, and the instability guard on a bad time step.
#include "TestScenes.h"

#include <cmath>

namespace vbox::test {
namespace {

// Balls dropped into a walled box: floor, left and right walls.
void boxOfBalls(World &w, const Material &m, int nx, int ny) {
  ASSERT_EQ(w.createWall(0, 0.0, 0.0, 20.0, 0.0, 1e7, 1e7, m.fric), Status::Ok);
  ASSERT_EQ(w.createWall(1, 0.0, 30.0, 0.0, 0.0, 1e7, 1e7, m.fric), Status::Ok);
  ASSERT_EQ(w.createWall(2, 20.0, 0.0, 20.0, 30.0, 1e7, 1e7, m.fric), Status::Ok);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      addBall(w, 1.0 + 1.2 * i + 0.1 * (j % 2), 1.0 + 1.3 * j, 0.45 + 0.05 * ((i + j) % 3), m);
  ASSERT_EQ(w.setGravity(0.0, -9.8), Status::Ok);
}

TEST(Energy, ConservedWithoutDampingAndFriction) {
  World w;
  boxOfBalls(w, linear(2500.0, 1e9, 1e9), 12, 8);
  ASSERT_EQ(w.setTimeStep(5e-5), Status::Ok);
  ASSERT_EQ(w.cycle(20000), Status::Ok) << w.lastError();
  const EnergyLedger &l = w.ledger();
  EXPECT_GT(l.kinetic + l.contactStrain, 1e4); // it fell and bounces
  EXPECT_EQ(l.slip, 0.0);
  EXPECT_EQ(l.damping, 0.0);
  EXPECT_LT(std::fabs(l.relativeResidual()), 1e-3);
}

TEST(Energy, HertzPairRebound) {
  World w;
  ASSERT_EQ(w.setDisk(false), Status::Ok);
  Material m = hertz(2500.0, 2.9e9, 0.2);
  uint64_t a = addBall(w, -70.0, 0.0, 70.0, m);
  uint64_t b = addBall(w, 70.0, 0.0, 70.0, m);
  ASSERT_EQ(w.setVelocity(only(w, a), 1u, 1.0, 0.0, 0.0), Status::Ok);
  ASSERT_EQ(w.setVelocity(only(w, b), 1u, -1.0, 0.0, 0.0), Status::Ok);
  ASSERT_EQ(w.setTimeStep(1e-3), Status::Ok);
  ASSERT_EQ(w.cycle(500), Status::Ok); // mid-contact
  EXPECT_GT(w.ledger().contactStrain, 0.1 * 3.591888e9);
  EXPECT_LT(std::fabs(w.ledger().relativeResidual()), 1e-4);
}

TEST(Energy, FrictionAndDampingDissipate) {
  World w;
  boxOfBalls(w, linear(2500.0, 1e9, 1e9, 0.3, 0.4), 12, 8);
  ASSERT_EQ(w.setTimeStep(5e-5), Status::Ok);
  ASSERT_EQ(w.cycle(20000), Status::Ok) << w.lastError();
  const EnergyLedger &l = w.ledger();
  EXPECT_GT(l.slip, 0.0);
  EXPECT_GT(l.damping, 0.0);
  EXPECT_LT(std::fabs(l.relativeResidual()), 1e-2);
}

TEST(Energy, GuardStopsATooLargeTimeStep) {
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
  // The state handed to the hook is a good one: finite everywhere.
  for (double y : w.particles().y)
    EXPECT_TRUE(std::isfinite(y));
}

// Two of the manual's 60 m Hertz spheres squeezed slowly between a fixed and a moving wall
// (0.5 m/s, damped), as the bonded push loads its base: the overlap passes R/2 while closing
// by about 2e-4 R per step. That is a loaded pile, not an instability: the run goes on and the
// ledger balances.
TEST(Energy, SlowlySqueezedHertzPairPassesHalfTheRadius) {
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
}

// A 60 m Hertz sphere hitting a wall at 400 m/s closes 20 m = R/3 per step at DT 0.05 s: the
// guard stops it once the overlap passes R/2, before the ball can pass through.
TEST(Energy, GuardStopsAnImpactTooFastToResolve) {
  World w;
  ASSERT_EQ(w.setDisk(false), Status::Ok);
  ASSERT_EQ(w.createWall(0, 0.0, 1000.0, 0.0, -1000.0, 0.0, 0.0, 0.0), Status::Ok);
  uint64_t a = addBall(w, 100.0, 0.0, 60.0, hertz(2500.0, 2.9e9, 0.2));
  ASSERT_EQ(w.setVelocity(only(w, a), 1u, -400.0, 0.0, 0.0), Status::Ok);
  ASSERT_EQ(w.setTimeStep(0.05), Status::Ok);
  EXPECT_EQ(w.cycle(100), Status::Instability);
  EXPECT_NE(w.lastError().find("overlap exceeds half the smaller radius"), std::string::npos)
      << w.lastError();
}

} // namespace
} // namespace vbox::test
