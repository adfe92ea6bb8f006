// Energy ledger (ARCHITECTURE.md §5, PHYSICS.md §10): conservation without damping and
// friction, and dissipation booked when they act (the guard: InstabilityGuardTest.cpp).
#include "TestScenes.h"

#include <cmath>

namespace vbox::test {
namespace {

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

} // namespace
} // namespace vbox::test
