// Unit tests of the collapse of a generated pack (runtime/stability/GenCollapse.h,
// docs/stability.md "Collapse of a generated pack"): expected values are worked by hand from
// the formulas (fraction, drop, √(2g(1−α)h), Johnson's (5mv²/(4h_n))^{2/5}).
#include "stability/GenCollapse.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vbox::stability {
namespace {

/// The manual's extens_rigid first phase: GEN NUM 100000 of 60/80 m Hertz spheres in a
/// 30 km × 25 km region, DEN 2.5e3, SHEAR 2.9e9, POISS 0.2, DAMP 0.4, gravity 10.
SceneInput extensPile() {
  SceneInput pile;
  pile.mass = MassConvention::Sphere;
  pile.load.gravity = 10.0;
  for (double r : {60.0, 80.0}) {
    MaterialKind k;
    k.model = ContactModel::Hertz;
    k.density = 2.5e3;
    k.shear = 2.9e9;
    k.poiss = 0.2;
    k.radius = r;
    k.damp = 0.4;
    pile.kinds.push_back(k);
  }
  return pile;
}

const GenRegion kExtensRegion{100000.0, {60.0, 80.0}, 30000.0, 25000.0};

TEST(GenCollapse, FractionIsNumOverAreaUpToRsaSaturation) {
  EXPECT_DOUBLE_EQ(generatedFraction(kExtensRegion), kRsaJammingFraction);
  // 1000 unit disks in 100 × 100: π·1000/10⁴, far below saturation.
  EXPECT_NEAR(generatedFraction({1000.0, {1.0}, 100.0, 100.0}), 0.314159, 1e-6);
  // A radius listed twice counts twice: mean r² of (1, 1, 2) is 2.
  EXPECT_NEAR(generatedFraction({100.0, {1.0, 1.0, 2.0}, 100.0, 100.0}), 0.0628319, 1e-7);
  EXPECT_EQ(generatedFraction({1000.0, {1.0}, 0.0, 100.0}), 0.0);
}

TEST(GenCollapse, DropAndSpeed) {
  EXPECT_NEAR(collapseDrop(25000.0, kRsaJammingFraction, 0.85), 8909.60, 0.01);
  EXPECT_EQ(collapseDrop(25000.0, 0.9, 0.85), 0.0); // denser than settled: no collapse
  // Local damping leaves g(1−α) for a falling particle.
  EXPECT_NEAR(collapseSpeed(10.0, 0.4, 8909.60), 326.979, 1e-3);
  EXPECT_NEAR(collapseSpeed(-9.8, 0.0, 10.0), 14.0, 1e-9);
}

TEST(GenCollapse, ExtensRigidAtTheManualsDtIsWarned) {
  GenCollapse c = genCollapse(extensPile(), kExtensRegion, 0.05);
  EXPECT_NEAR(c.drop, 8909.60, 0.01);
  EXPECT_NEAR(c.speed, 326.979, 1e-3);
  // Johnson: δ/R = (5mv²/(4h_n))^{2/5}/R, the same for 60 and 80 m (δ ∝ R for Hertz spheres).
  EXPECT_NEAR(c.overlapRatio, 0.69968, 1e-4);
  EXPECT_NEAR(c.closingRatio, 0.272482, 1e-5); // 326.98·0.05/60
  EXPECT_DOUBLE_EQ(c.minRadius, 60.0);
  EXPECT_NEAR(c.resolvedStep, 0.0275542, 1e-6); // ½·(1−0.6997)·60/326.98
  EXPECT_EQ(c.verdict, Verdict::Warned);        // measured: the guard stops it at step 941
}

TEST(GenCollapse, VerdictAgainstDt) {
  // Measured in docs/stability.md: 0.025 and 0.02 run past the collapse, 0.05 stops.
  EXPECT_EQ(genCollapse(extensPile(), kExtensRegion, 0.025).verdict, Verdict::Stable);
  EXPECT_EQ(genCollapse(extensPile(), kExtensRegion, 0.02).verdict, Verdict::Stable);
  // 0.70 + 326.98·0.1/60 = 1.24 R: the overlap plus one step passes a full radius.
  EXPECT_EQ(genCollapse(extensPile(), kExtensRegion, 0.1).verdict, Verdict::Refused);
}

TEST(GenCollapse, AShortRunEndsBeforeTheTopLands) {
  // After 10 s the pack falls at g(1−α)·10 = 60 m/s; the top lands after √(2·8909.6/6) = 54.5 s.
  GenCollapse early = genCollapse(extensPile(), kExtensRegion, 0.05, 10.0);
  EXPECT_NEAR(early.speed, 60.0, 1e-9);
  EXPECT_FALSE(early.fallComplete);
  EXPECT_EQ(early.verdict, Verdict::Stable);
  GenCollapse landed = genCollapse(extensPile(), kExtensRegion, 0.05, 55.0);
  EXPECT_NEAR(landed.speed, 326.979, 1e-3);
  EXPECT_TRUE(landed.fallComplete);
  EXPECT_EQ(landed.verdict, Verdict::Warned);
}

TEST(GenCollapse, PushSceneIsStable) {
  // push.py: the same material GENed in 40 km × 9.99 km, gravity 9.8, DT 0.05.
  SceneInput pile = extensPile();
  pile.load.gravity = 9.8;
  GenCollapse c = genCollapse(pile, {100000.0, {60.0, 80.0}, 39990.0, 9990.0}, 0.05);
  EXPECT_NEAR(c.speed, 204.619, 1e-3);
  EXPECT_NEAR(c.overlapRatio, 0.48088, 1e-4);
  EXPECT_NEAR(c.closingRatio, 0.170516, 1e-5);
  EXPECT_EQ(c.verdict, Verdict::Stable);
}

TEST(GenCollapse, LinearImpactAndNoGravity) {
  SceneInput pile;
  pile.mass = MassConvention::Sphere;
  pile.load.gravity = 10.0;
  MaterialKind k;
  k.model = ContactModel::Linear;
  k.density = 2.5e3;
  k.kn = 1e9;
  k.radius = 0.5;
  pile.kinds = {k};
  // Drop 10 m: 1000 unit-ish disks placed at 0.425 of the area, half the settled 0.85.
  GenRegion region{1000.0, {0.5}, 1000.0 * std::acos(-1.0) * 0.25 / (0.425 * 20.0), 20.0};
  GenCollapse c = genCollapse(pile, region, 1e-3);
  EXPECT_NEAR(c.drop, 10.0, 1e-9);
  EXPECT_NEAR(c.speed, 14.1421, 1e-4);
  // v·√(m/k) with the ball-ball series spring kn/2, over R.
  EXPECT_NEAR(c.overlapRatio, 0.0457646, 1e-6);
  EXPECT_EQ(c.verdict, Verdict::Stable);
  // Soft particles: kn 1e7 drives 0.458 R deep, but at DT 1e-3 a step advances only
  // 0.028 R, below the guard's trigger: it never judges such a contact, nor does the check.
  pile.kinds[0].kn = 1e7;
  GenCollapse soft = genCollapse(pile, region, 1e-3);
  EXPECT_NEAR(soft.overlapRatio, 0.457646, 1e-5);
  EXPECT_NEAR(soft.resolvedStep, 0.5 * (1.0 - 0.457646) * 0.5 / 14.1421, 1e-6);
  EXPECT_EQ(soft.verdict, Verdict::Stable);
  // 0.283 R per step, above half the margin (0.271 R): warned; 0.566 R: 0.46 + 0.57 ≥ 1.
  EXPECT_EQ(genCollapse(pile, region, 1e-2).verdict, Verdict::Warned);
  EXPECT_EQ(genCollapse(pile, region, 2e-2).verdict, Verdict::Refused);
  pile.kinds[0].kn = 1e5; // 4.6 R deep: whatever DT, a step above R/20 is refused
  EXPECT_NEAR(genCollapse(pile, region, 1e-3).resolvedStep, 0.05 * 0.5 / 14.1421, 1e-7);
  EXPECT_EQ(genCollapse(pile, region, 2e-3).verdict, Verdict::Refused);
  pile.load.gravity = 0.0;
  GenCollapse still = genCollapse(pile, region, 1.0);
  EXPECT_EQ(still.speed, 0.0);
  EXPECT_EQ(still.verdict, Verdict::Stable);
}

} // namespace
} // namespace vbox::stability
