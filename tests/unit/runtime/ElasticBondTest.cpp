// V9 elastic (parallel-type) bond (PHYSICS.md §8, §12): stiffness, tension, shear and rotation
// breakage, slab vs circle break forces.
#include "TestScenes.h"

#include "contact/ElasticBond.h"

#include <cmath>

namespace vbox::test {
namespace {

constexpr double kR = 70.0, kEb = 2e8, kSigma = 2e7, kTau = 4e7;

struct BondedPair {
  World w;
  uint64_t a = 0, b = 0;
  explicit BondedPair(bool disk) {
    EXPECT_EQ(w.setDisk(disk), Status::Ok);
    Material m = linear(2500.0, 1e8, 1e8);
    a = addBall(w, 0.0, 0.0, kR, m);
    b = addBall(w, 2 * kR, 0.0, kR, m);
    EXPECT_EQ(w.createElasticBonds(all(w), kEb, kEb, kSigma, kTau, 1e-6, 1.0, true, 0.3),
              Status::Ok);
    EXPECT_EQ(w.intactBondCount(), 1u);
    EXPECT_EQ(w.fix(all(w), VBOX_FIX_X | VBOX_FIX_Y | VBOX_FIX_SPIN), Status::Ok);
    EXPECT_EQ(w.setTimeStep(1e-3), Status::Ok);
  }
  // Steps until the bond breaks; the bond's force just before is kept in lastFn/lastFs.
  uint64_t stepsUntilBroken(double *lastFn = nullptr, double *lastFs = nullptr) {
    uint64_t k = 0;
    while (w.intactBondCount() == 1 && k < 100000) {
      if (lastFn) *lastFn = w.bonds().hot[0].fn;
      if (lastFs) *lastFs = w.bonds().hot[0].fs;
      EXPECT_EQ(w.cycle(1), Status::Ok);
      ++k;
    }
    return k;
  }
};

TEST(ElasticBond, StiffnessV9) {
  vbox_bond_params b{};
  vbox_bond_cold c{};
  elasticBondSprings(&b, &c, true, kR, kR, kEb, kEb);
  EXPECT_NEAR(b.knA / c.area, 1.428571e6, 1.0);
  EXPECT_DOUBLE_EQ(c.area, 140.0);
  EXPECT_NEAR(b.knA, 2.0e8, 1e-3);
  EXPECT_NEAR(b.knI, 3.266667e11, 1e5);
  elasticBondSprings(&b, &c, false, kR, kR, kEb, kEb);
  EXPECT_NEAR(c.area, 1.539380e4, 0.1);
  EXPECT_NEAR(b.knA, 2.199115e10, 1e4);
  EXPECT_NEAR(b.knI, 2.693916e13, 1e7);
}

TEST(ElasticBond, TensionBreaksAtElongationV9) {
  BondedPair s(true);
  ASSERT_EQ(s.w.setVelocity(only(s.w, s.b), 1u, 1.0, 0.0, 0.0), Status::Ok);
  double fn = 0.0;
  uint64_t k = s.stepsUntilBroken(&fn);
  EXPECT_NEAR(k * 1e-3, 14.0, 2e-3);
  EXPECT_NEAR(-fn, 2.8e9, 2.8e9 * 2e-4); // slab break force
  ASSERT_EQ(s.w.cycle(1), Status::Ok);
  EXPECT_EQ(s.w.particles().fx[at(s.w, s.b)], 0.0);
}

TEST(ElasticBond, CircleSectionBreakForceV9) {
  BondedPair s(false);
  ASSERT_EQ(s.w.setVelocity(only(s.w, s.b), 1u, 1.0, 0.0, 0.0), Status::Ok);
  double fn = 0.0;
  uint64_t k = s.stepsUntilBroken(&fn);
  EXPECT_NEAR(k * 1e-3, 14.0, 2e-3);
  EXPECT_NEAR(-fn, 3.078761e11, 3.078761e11 * 2e-4);
}

TEST(ElasticBond, ShearBreaksAtSlipV9) {
  BondedPair s(true);
  ASSERT_EQ(s.w.setVelocity(only(s.w, s.b), 2u, 0.0, 2.0, 0.0), Status::Ok);
  double fs = 0.0;
  uint64_t k = s.stepsUntilBroken(nullptr, &fs);
  // The slip of 28 m is measured along the tangent, which turns as b moves: the offset y
  // reaches it at 140 sinh(28/140) = 28.1875 m.
  EXPECT_NEAR(k * 1e-3 * 2.0, 140.0 * std::sinh(0.2), 4e-3);
  EXPECT_NEAR(std::fabs(fs), 5.6e9, 5.6e9 * 5e-3);
}

TEST(ElasticBond, RotationBreaksAtAngleV9) {
  BondedPair s(true);
  // Opposite spins: the contact point does not slide, the pair only bends.
  ASSERT_EQ(s.w.setVelocity(only(s.w, s.a), 4u, 0.0, 0.0, -0.005), Status::Ok);
  ASSERT_EQ(s.w.setVelocity(only(s.w, s.b), 4u, 0.0, 0.0, 0.005), Status::Ok);
  uint64_t k = s.stepsUntilBroken();
  EXPECT_NEAR(k * 1e-3 * 0.01, 0.2, 0.2 * 1e-3);
}

TEST(ElasticBond, FricSetsBallFriction) {
  BondedPair s(true);
  EXPECT_EQ(s.w.particles().fric[at(s.w, s.a)], 0.3);
}

// Tension, shear and rotation coupled, spins free, no damping, no contact (a 1 m gap inside
// TOLERATE): the bond alone must conserve energy. A sign error in the shear/moment coupling
// or a wrong lever arm would make bonded rotation an energy source; V9's separate loads with
// spins fixed cannot see it.
TEST(ElasticBond, FreeSpinningPairConservesEnergy) {
  World w;
  ASSERT_EQ(w.setDisk(false), Status::Ok);
  Material m = hertz(2500.0, 2.9e9, 0.2, 0.3);
  uint64_t a = addBall(w, 0.0, 0.0, 60.0, m);
  uint64_t b = addBall(w, 141.0, 0.0, 80.0, m);
  ASSERT_EQ(w.createElasticBonds(all(w), kEb, kEb, 1e20, 1e20, 10.0, 1.0, true, 0.3),
            Status::Ok);
  ASSERT_EQ(w.setVelocity(only(w, b), 7u, 0.3, 1.0, 0.02), Status::Ok);
  ASSERT_EQ(w.setVelocity(only(w, a), 4u, 0.0, 0.0, -0.01), Status::Ok);
  ASSERT_EQ(w.setTimeStep(5e-4), Status::Ok);
  for (int k = 0; k < 10; ++k) {
    ASSERT_EQ(w.cycle(4000), Status::Ok) << w.lastError();
    EXPECT_LT(std::fabs(w.ledger().relativeResidual()), 1e-6);
  }
  EXPECT_GT(w.ledger().bondStrain, 1e8); // the bond is loaded
  EXPECT_EQ(w.ledger().contactStrain, 0.0);
  EXPECT_EQ(w.intactBondCount(), 1u);
}

// A bonded row of the manual's spheres (60 and 80 m, DAMP 0.4, FRIC 0.3) pushed by a wall at
// 2 m/s against a fixed one, as in the push scene: bonds, Hertz contacts, slip and walls
// together must not create energy: the residual stays below 1e-3 of the wall's work (a
// flipped bond moment makes it 1e4 times the work).
TEST(ElasticBond, PushedBondedRowGainsNoEnergy) {
  World w;
  ASSERT_EQ(w.setDisk(false), Status::Ok);
  ASSERT_EQ(w.createWall(0, 0.0, 1000.0, 0.0, -1000.0, 0.0, 0.0, 0.3), Status::Ok);
  ASSERT_EQ(w.createWall(1, 700.0, -1000.0, 700.0, 1000.0, 0.0, 0.0, 0.3), Status::Ok);
  Material m = hertz(2500.0, 2.9e9, 0.2, 0.3, 0.4);
  double x = 0.0;
  for (int k = 0; k < 5; ++k) {
    double r = k % 2 ? 80.0 : 60.0;
    addBall(w, x + r, 3.0 * (k % 2), r, m);
    x += 2.0 * r;
  }
  ASSERT_EQ(w.createElasticBonds(all(w), kEb, kEb, kSigma, kTau, 1.0, 1.0, true, 0.3),
            Status::Ok);
  ASSERT_EQ(w.intactBondCount(), 4u);
  ASSERT_EQ(w.setWallVelocity(0, 2.0, 0.0), Status::Ok);
  ASSERT_EQ(w.setTimeStep(0.05), Status::Ok);
  ASSERT_EQ(w.cycle(600), Status::Ok) << w.lastError();
  const EnergyLedger &l = w.ledger();
  EXPECT_GT(l.wallWork, 1e12);
  EXPECT_LT(std::fabs(l.residual()), 1e-3 * l.wallWork);
}

} // namespace
} // namespace vbox::test
