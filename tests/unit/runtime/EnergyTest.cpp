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
// step): a linear elastic system, whose energy leapfrog keeps. Measured |residual| 4.3e-5
// after 20,000 steps at half the critical step, not growing, and the same to 1 % with the
// centres moved by up to 1e-10 m (1.1e-4 from the suite's LOAD file; LAMMPS on that: within
// 9e-4 of its start, bounded, with its full-step kinetic energy). Bound 1e-3.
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
// critical step and 1.6e-4 at 0.125. The rattle is chaotic, so rounding picks the
// trajectory: over six starts (the suite's LOAD file, centres moved by 1e-12 to 1e-11 m)
// 0.077-0.17 and 1.5e-4-2.0e-3, ratio 43 or more. Bounds: the finer run below 5e-3, and at
// least 8x (the (0.35/0.125)^2 of a second-order error) below the coarser.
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

// 96 balls of R 63-77 m (density 2500, undamped) dropped 1.5 km into a box of three walls
// under gravity for 200 s with friction mu: Hertz-Mindlin spheres (G 2.9 GPa, nu 0.2) or
// linear ones (KN = KS = 1e13 N/m, walls too). Returns the relative residual.
double frictionalDropResidual(bool hertzModel, double mu, double dt, Status *status) {
  World w;
  runOnOneThread(w);
  EXPECT_EQ(w.setDisk(false), Status::Ok);
  Material m = hertzModel ? hertz(2500.0, 2.9e9, 0.2, mu) : linear(2500.0, 1e13, 1e13, mu);
  const double s = 140.0, k = hertzModel ? 1e7 : 1e13;
  EXPECT_EQ(w.createWall(0, 0.0, 0.0, 20.0 * s, 0.0, k, k, mu), Status::Ok);
  EXPECT_EQ(w.createWall(1, 0.0, 30.0 * s, 0.0, 0.0, k, k, mu), Status::Ok);
  EXPECT_EQ(w.createWall(2, 20.0 * s, 0.0, 20.0 * s, 30.0 * s, k, k, mu), Status::Ok);
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 12; ++i)
      addBall(w, s * (1.0 + 1.2 * i + 0.1 * (j % 2)), s * (1.0 + 1.3 * j),
              s * (0.45 + 0.05 * ((i + j) % 3)), m);
  EXPECT_EQ(w.setGravity(0.0, -9.8), Status::Ok);
  EXPECT_EQ(w.setTimeStep(dt), Status::Ok);
  *status = w.cycle(static_cast<uint64_t>(200.0 / dt + 0.5));
  EXPECT_GT(w.ledger().slip, 1e15) << "mu " << mu << " DT " << dt; // it slid and stuck
  return w.ledger().relativeResidual();
}

// The ledger books the Mindlin shear springs by their trapezoid work, so the residual is
// integration error and converges. Measured at mu 0.3: -5.6e-4 at DT 0.02 s, -6.8e-5 at
// 0.01, -2.0e-5 at 0.005 (slip 1.6e15 J); with the strain formula 1/2 F_s^2/k_s it was
// 3.7e-3, 2.8e-4, -1.6e-3: no convergence. Bounds: 2e-4 at DT 0.005 s (10x the
// measurement) and at least 4x below the DT 0.02 s run (27x measured, 16x for second order).
TEST(Energy, FrictionalHertzResidualConvergesWithTimeStep) {
  Status status;
  double coarse = frictionalDropResidual(true, 0.3, 0.02, &status);
  EXPECT_EQ(status, Status::Ok);
  double fine = frictionalDropResidual(true, 0.3, 0.005, &status);
  EXPECT_EQ(status, Status::Ok);
  EXPECT_LT(std::fabs(fine), 2e-4);
  EXPECT_GT(std::fabs(coarse), 4.0 * std::fabs(fine));
}

// Sticking shear springs (mu 100) still carry force when their contact opens; the spring
// force then drops to 0, and the ledger books what it had (its last half-kick's work, and a
// linear spring's 1/2 F_s^2/k_s) as dissipation. Sticking Mindlin springs also dissipate by
// hysteresis (loaded stiffer than unloaded). Measured: Hertz -1.6e-4 at DT 0.01 s (2.1e-2
// without the opening term; 0.15 with the strain formula, which the guard took for energy
// from nothing and stopped the run); linear -5.3e-4 at 0.005 s (-0.89 without the opening
// term). Bounds 1e-3 and 3e-3.
TEST(Energy, StickingShearSpringsThatOpenAreBookedAsDissipation) {
  Status status;
  double hertzResidual = frictionalDropResidual(true, 100.0, 0.01, &status);
  EXPECT_EQ(status, Status::Ok);
  EXPECT_LT(std::fabs(hertzResidual), 1e-3);
  double linearResidual = frictionalDropResidual(false, 100.0, 0.005, &status);
  EXPECT_EQ(status, Status::Ok);
  EXPECT_LT(std::fabs(linearResidual), 3e-3);
}

// A wall moving at constant speed into a linear ball: the force is linear in x - x_w, so
// leapfrog's kinetic and strain change by exactly the trapezoid work over each step, and the
// only residual left is the wall work's rectangle F^n v_w dt against that trapezoid: minus
// half the last step's wall work (the sum telescopes; docs/physics.md, "Wall work").
// Measured: equal to 2e-14 of the scale at every step of the contact, while the residual
// itself is up to 4.8e-2 of the scale (a short, violent push: 4 J of 320 J at step 40).
TEST(Energy, MovingWallWorkIsAheadByHalfItsLastStep) {
  World w;
  runOnOneThread(w);
  ASSERT_EQ(w.createWall(0, 0.0, 10.0, 0.0, -10.0, 1e7, 1e7, 0.0), Status::Ok);
  ASSERT_EQ(w.setWallVelocity(0, 2.0, 0.0), Status::Ok);
  addBall(w, 0.5, 0.0, 0.5, linear(2500.0, 1e7, 1e7)); // touching, no force at step 0
  ASSERT_EQ(w.setTimeStep(1e-4), Status::Ok);
  double wallWork = 0.0, largest = 0.0;
  for (int step = 0; step < 200; ++step) { // the contact lasts about 440 steps
    ASSERT_EQ(w.cycle(1), Status::Ok) << w.lastError();
    const EnergyLedger &l = w.ledger();
    double lastStep = l.wallWork - wallWork;
    wallWork = l.wallWork;
    if (step < 10)
      continue;
    ASSERT_GT(lastStep, 0.0);
    EXPECT_NEAR(l.residual(), -0.5 * lastStep, 1e-12 * l.scale()) << "step " << step;
    largest = std::fmax(largest, std::fabs(l.residual()) / l.scale());
  }
  EXPECT_GT(largest, 1e-2);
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
