// V8 contact bond (PHYSICS.md §7, §12): tension and shear breakage at n_bond/K and s_bond/ks,
// then an ordinary contact; creation rule; BOND BREAK by selection; Hertz rejected.
#include "TestScenes.h"

#include <cmath>

namespace vbox::test {
namespace {

struct BondedPair {
  World w;
  uint64_t a = 0, b = 0;
  BondedPair() {
    Material m = linear(2500.0, 1e4, 1e4, 0.3);
    a = addBall(w, 0.0, 0.0, 0.5, m);
    b = addBall(w, 1.0, 0.0, 0.5, m);
    EXPECT_EQ(w.createContactBonds(all(w), 100.0, 100.0, 1e-6, 1.0), Status::Ok);
    EXPECT_EQ(w.intactBondCount(), 1u);
    EXPECT_EQ(w.fix(all(w), VBOX_FIX_X | VBOX_FIX_Y | VBOX_FIX_SPIN), Status::Ok);
    EXPECT_EQ(w.setTimeStep(1e-3), Status::Ok);
  }
  uint64_t stepsUntilBroken() {
    uint64_t k = 0;
    while (w.intactBondCount() == 1 && k < 10000) {
      EXPECT_EQ(w.cycle(1), Status::Ok);
      ++k;
    }
    return k;
  }
};

TEST(ContactBond, TensionBreaksAtNbondOverKV8) {
  BondedPair s;
  ASSERT_EQ(s.w.setVelocity(only(s.w, s.b), 1u, 0.01, 0.0, 0.0), Status::Ok);
  uint64_t k = s.stepsUntilBroken();
  EXPECT_GE(k, 1999u);
  EXPECT_LE(k, 2002u);
  const ParticleStore &p = s.w.particles();
  EXPECT_NEAR(p.x[at(s.w, s.b)] - 1.0, 0.02, 2e-5);
  ASSERT_EQ(s.w.cycle(1), Status::Ok);
  EXPECT_EQ(p.fx[at(s.w, s.b)], 0.0); // no longer a contact
  EXPECT_EQ(s.w.brokenBondCount(), 1u);
}

TEST(ContactBond, TensionBeforeBreakIsCarried) {
  BondedPair s;
  ASSERT_EQ(s.w.setVelocity(only(s.w, s.b), 1u, 0.01, 0.0, 0.0), Status::Ok);
  ASSERT_EQ(s.w.cycle(1000), Status::Ok);
  // gap 0.01 m at K = 5e3 N/m: 50 N of tension pulls b back (-x).
  EXPECT_NEAR(s.w.particles().fx[at(s.w, s.b)], -50.0, 0.1);
}

TEST(ContactBond, ShearBreaksAtSbondOverKsV8) {
  BondedPair s;
  ASSERT_EQ(s.w.setVelocity(only(s.w, s.b), 2u, 0.0, 0.01, 0.0), Status::Ok);
  uint64_t k = s.stepsUntilBroken();
  EXPECT_GE(k, 1999u);
  EXPECT_LE(k, 2002u);
  EXPECT_NEAR(s.w.particles().y[at(s.w, s.b)], 0.02, 2e-5);
}

TEST(ContactBond, CreationRuleAndBreakBySelection) {
  World w;
  Material m = linear(2500.0, 1e4, 1e4);
  // A line 0-1-2 with centres 0.9 apart (cratio 0.9): rext 0.9 bonds 0-1 and 1-2 only.
  for (int k = 0; k < 3; ++k)
    addBall(w, 0.9 * k, 0.0, 0.5, m);
  addBall(w, 10.0, 0.0, 0.5, m); // far away: never bonded
  ASSERT_EQ(w.createContactBonds(all(w), 1.0, 1.0, 1e-6, 0.9), Status::Ok);
  EXPECT_EQ(w.intactBondCount(), 2u);
  // Re-issuing overwrites strengths instead of adding bonds.
  ASSERT_EQ(w.createContactBonds(all(w), 5.0, 5.0, 1e-6, 0.9), Status::Ok);
  EXPECT_EQ(w.intactBondCount(), 2u);
  EXPECT_EQ(w.bonds().paramsOf(0).fnc, 5.0);
  Selection firstTwo;
  for (uint32_t i = 0; i < w.particles().size(); ++i)
    if (w.particles().x[i] < 1.0)
      firstTwo.push_back(i);
  ASSERT_EQ(w.breakBonds(firstTwo), Status::Ok);
  EXPECT_EQ(w.intactBondCount(), 1u);
  EXPECT_EQ(w.brokenBondCount(), 1u);
}

TEST(ContactBond, HertzRejected) {
  World w;
  addBall(w, 0.0, 0.0, 0.5, hertz(2500.0, 1e9, 0.2));
  addBall(w, 1.0, 0.0, 0.5, hertz(2500.0, 1e9, 0.2));
  EXPECT_EQ(w.createContactBonds(all(w), 1.0, 1.0, 1e-6, 1.0), Status::InvalidInput);
  EXPECT_NE(w.lastError().find("linear"), std::string::npos);
}

} // namespace
} // namespace vbox::test
