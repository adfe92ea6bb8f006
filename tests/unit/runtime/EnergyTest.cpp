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

// The bounded linear lattice of tests/stability/linear_stiff_*.py: 12 x 12 discs of R = 1 mm
// (m = 7.854e-3 kg), KN = KS = 1e12 (K = 5e11 N/m a contact), spacing 2R(1 - 5e-4), lower-left
// centre at (2R, 2R), frictionless and undamped, in four linear walls moved `press` metres
// into the lattice from where they just touch it. Returns the critical step 2 sqrt(m/(6K)).
double boundedLinearLattice(World &w, double press) {
  runOnOneThread(w);
  const double r = 1e-3, a = 2.0 * r * (1.0 - 5e-4), rowHeight = a * std::sqrt(3.0) / 2.0;
  const double left = r + press, bottom = r + press;
  const double right = 2.0 * r + a * 11.5 + r - press, top = 2.0 * r + rowHeight * 11 + r - press;
  EXPECT_EQ(w.createWall(0, 0.0, bottom, 0.027, bottom, 1e12, 1e12, 0.0), Status::Ok);
  EXPECT_EQ(w.createWall(1, left, 0.023, left, 0.0, 1e12, 1e12, 0.0), Status::Ok);
  EXPECT_EQ(w.createWall(2, right, 0.0, right, 0.023, 1e12, 1e12, 0.0), Status::Ok);
  EXPECT_EQ(w.createWall(3, 0.027, top, 0.0, top, 1e12, 1e12, 0.0), Status::Ok);
  Material m = linear(2500.0, 1e12, 1e12);
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 12; ++i)
      addBall(w, 2.0 * r + a * (i + 0.5 * (j % 2)), 2.0 * r + rowHeight * j, r, m);
  double mass = 2500.0 * M_PI * r * r;
  return 2.0 * std::sqrt(mass / (6.0 * 5e11));
}

// Walls pressed 2 um in keep the lattice's contacts closed (about 0.01 contact onsets a
// step): a linear elastic system, whose energy leapfrog keeps. Measured |residual| 1.1e-4
// after 20,000 steps at half the critical step, not growing (LAMMPS, the same scene: within
// 9e-4 of its start, bounded, with its full-step kinetic energy); the bound 1e-3 leaves a
// margin of 9 for another rounding's trajectory.
TEST(Energy, BoundedLinearLatticeKeepsEnergyAtHalfTheCriticalStep) {
  World w;
  double critical = boundedLinearLattice(w, 2e-6);
  ASSERT_EQ(w.setTimeStep(0.5 * critical), Status::Ok);
  ASSERT_EQ(w.cycle(20000), Status::Ok) << w.lastError();
  const EnergyLedger &l = w.ledger();
  EXPECT_GT(l.kinetic, 1.0); // it vibrates: the walls load the outer rows
  EXPECT_LT(std::fabs(l.relativeResidual()), 1e-3);
}

// Walls just touching: the lattice expands into them and rattles, about 20 contacts opening
// or closing every step. Each onset or release of a linear contact within a step (where the
// force has its kink) changes the energy by O((omega dt)^2), more often up than down, so the
// energy grows: leapfrog's integration error, not the ledger's (LAMMPS's velocity Verlet on
// this scene follows the same trajectory and gains as much, docs/physics.md §10). It shrinks
// faster than (DT)^2: over the same 1.64 ms, measured |residual| 0.17 at 0.35 of the
// critical step and 1.6e-4 at 0.125 (0.077 and 1.8e-3 from the suite's LOAD file, whose
// rounding starts another trajectory of this chaotic rattle). Bounds: the finer run below
// 5e-3, and at least 8x (the (0.35/0.125)^2 of a second-order error) below the coarser.
TEST(Energy, RattlingLinearLatticeErrorShrinksWithTimeStep) {
  double residual[2];
  const double fraction[2] = {0.35, 0.125};
  for (int level = 0; level < 2; ++level) {
    World w;
    double dt = fraction[level] * boundedLinearLattice(w, 0.0);
    ASSERT_EQ(w.setTimeStep(dt), Status::Ok);
    ASSERT_EQ(w.cycle(static_cast<uint64_t>(16000.0 / fraction[level])), Status::Ok)
        << w.lastError();
    residual[level] = std::fabs(w.ledger().relativeResidual());
  }
  EXPECT_LT(residual[1], 5e-3);
  EXPECT_GT(residual[0], 8.0 * residual[1]);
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
