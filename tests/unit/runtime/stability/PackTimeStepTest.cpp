// The critical time step of a known starting pack (runtime/stability/PackTimeStep.h): real
// stiffness sums from actual contacts, bonds and walls, with hand-computed values.
#include "stability/PackTimeStep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace vbox::stability {
namespace {

constexpr double kPi = std::numbers::pi;

PackParticle linearDisc(double x, double y, double fric = 0.5, double damp = 0.0) {
  PackParticle p;
  p.x = x, p.y = y, p.radius = 1.0;
  MassProperties mp = particleMass(1.0, 1000.0, MassConvention::Disk);
  p.mass = mp.mass, p.inertia = mp.inertia;
  p.kn = p.ks = 1e6;
  p.fric = fric;
  p.damp = damp;
  return p;
}

PackParticle hertzSphere(double x, double y, double radius) {
  PackParticle p;
  p.x = x, p.y = y, p.radius = radius;
  MassProperties mp = particleMass(radius, 2500.0, MassConvention::Sphere);
  p.mass = mp.mass, p.inertia = mp.inertia;
  p.model = ContactModel::Hertz;
  p.shear = 2.9e9, p.poiss = 0.2;
  return p;
}

TEST(PackTimeStep, LinearPairWithFrictionIsLimitedByTranslation) {
  PackInput in;
  in.particles = {linearDisc(0.0, 0.0), linearDisc(1.99, 0.0)}; // overlap 0.01 m
  PackEstimate e = estimatePack(in);
  // k_tran = 5e5 + 5e5 (springs in series); m = 1000π kg: √(m/k) = 0.056050 s.
  EXPECT_EQ(e.pairContacts, 1u);
  EXPECT_EQ(e.contacts, 1);
  EXPECT_NEAR(e.kTran, 1e6, 1e-6);
  // k_rot = k_s·(R − U/2)² = 5e5·0.995².
  EXPECT_NEAR(e.kRot, 5e5 * 0.995 * 0.995, 1e-6);
  EXPECT_EQ(e.limit, StepLimit::Translation);
  EXPECT_NEAR(e.pfcStep, std::sqrt(1000.0 * kPi / 1e6), 1e-12);
  EXPECT_NEAR(e.pfcStep, 0.056050, 1e-6);
  EXPECT_NEAR(e.critical, kPackFactor * e.pfcStep, 1e-15);
  EXPECT_NEAR(e.safeStep, kGuaranteedFactor * e.pfcStep, 1e-15);
  EXPECT_NEAR(e.maxOverlapRatio, 0.01, 1e-12);
}

TEST(PackTimeStep, FrictionlessContactsCarryNoShearSpring) {
  PackInput in;
  in.particles = {linearDisc(0.0, 0.0, 0.0), linearDisc(1.99, 0.0, 0.0)};
  PackEstimate e = estimatePack(in);
  EXPECT_NEAR(e.kTran, 5e5, 1e-6);
  EXPECT_EQ(e.kRot, 0.0);
  EXPECT_NEAR(e.pfcStep, 0.079267, 1e-6); // √(1000π / 5e5)
}

TEST(PackTimeStep, SeparatedParticlesHaveNoLimit) {
  PackInput in;
  in.particles = {linearDisc(0.0, 0.0), linearDisc(2.5, 0.0)};
  PackEstimate e = estimatePack(in);
  EXPECT_EQ(e.pairContacts, 0u);
  EXPECT_TRUE(std::isinf(e.critical));
  EXPECT_EQ(e.limit, StepLimit::None);
}

TEST(PackTimeStep, HertzHexagonMatchesTheCompressedLattice) {
  // A 60 m sphere in six contacts at U = 6 m (0.1 R): the tests/stability/heavy_overlap.py
  // lattice. hn = 2G√(2R̃)/(3(1−ν)) = 2.6473e10 N/m^1.5, tangent 1.5·hn·√6 = 9.727e10 N/m.
  PackInput in;
  in.particles.push_back(hertzSphere(0.0, 0.0, 60.0));
  for (int k = 0; k < 6; ++k)
    in.particles.push_back(
        hertzSphere(114.0 * std::cos(k * kPi / 3.0), 114.0 * std::sin(k * kPi / 3.0), 60.0));
  PackEstimate e = estimatePack(in);
  EXPECT_EQ(e.particle, 0u);
  EXPECT_EQ(e.contacts, 6);
  EXPECT_NEAR(e.kTran / 6.0, 9.727e10, 0.001e10);
  EXPECT_EQ(e.kRot, 0.0); // frictionless: the Mindlin springs slip
  EXPECT_NEAR(e.critical, 0.1245, 0.0001); // LAMMPS: 0.1245..0.1272 s
  // With friction the Mindlin spring at the contact force hn·U^1.5 joins in.
  for (PackParticle& p : in.particles)
    p.fric = 0.5;
  PackEstimate f = estimatePack(in);
  HertzContact c = hertzBallBall(60.0, 2.9e9, 0.2, 60.0, 2.9e9, 0.2);
  double ks = hertzShearStiffness(c, c.hn * 6.0 * std::sqrt(6.0));
  EXPECT_NEAR(f.kTran, 6.0 * (9.727e10 + ks), 0.006e10);
  EXPECT_LT(f.critical, e.critical);
}

TEST(PackTimeStep, ExtremesOfDifferentParticlesAreNotCombined) {
  // Particle 0 has six light contacts (U = 0.6 m); particles 7 and 8 share one deep contact
  // (U = 6 m). The largest coordination (6) with the largest overlap (0.1 R) is what the
  // a-priori model gave for this pack; the real sums are softer.
  PackInput in;
  in.particles.push_back(hertzSphere(0.0, 0.0, 60.0));
  for (int k = 0; k < 6; ++k)
    in.particles.push_back(
        hertzSphere(119.4 * std::cos(k * kPi / 3.0), 119.4 * std::sin(k * kPi / 3.0), 60.0));
  in.particles.push_back(hertzSphere(1000.0, 0.0, 60.0));
  in.particles.push_back(hertzSphere(1114.0, 0.0, 60.0));
  PackEstimate e = estimatePack(in);
  // Deep pair: one contact of 9.727e10 N/m; hexagon centre: 6 of 1.5·hn·√0.6 = 3.076e10.
  EXPECT_EQ(e.contacts, 6);
  EXPECT_NEAR(e.kTran, 6.0 * 1.5 * 2.6473e10 * std::sqrt(0.6), 0.01e11);
  EXPECT_NEAR(e.critical, 0.2214, 0.0005);
  EXPECT_GT(e.critical, 0.1245 * 1.7); // the combined extremes would have given 0.1245 s
}

TEST(PackTimeStep, ElasticBondAddsItsSpringsEvenApart) {
  PackInput in;
  in.particles = {linearDisc(0.0, 0.0, 0.0), linearDisc(2.1, 0.0, 0.0)};
  in.bonds.push_back({0, 1, BondKind::Elastic, 2e6, 1e6, 3e5});
  PackEstimate e = estimatePack(in);
  EXPECT_EQ(e.pairContacts, 0u);
  EXPECT_EQ(e.contacts, 0);
  EXPECT_EQ(e.bonds, 1);
  EXPECT_NEAR(e.kTran, 3e6, 1e-6);
  // Shear 1e6 at the lever R − U/2 = 1.05 m, plus bending 3e5.
  EXPECT_NEAR(e.kRot, 1e6 * 1.05 * 1.05 + 3e5, 1e-6);
  // √(m/k_tran) = √(1000π/3e6) = 0.032360 s below √(I/k_rot) = √(500π/1.4025e6) = 0.033466 s.
  EXPECT_EQ(e.limit, StepLimit::Translation);
  EXPECT_NEAR(e.pfcStep, 0.032360, 1e-6);
}

TEST(PackTimeStep, ContactBondKeepsBothSpringsAtTheSeparation) {
  PackInput in;
  in.particles = {linearDisc(0.0, 0.0, 0.0), linearDisc(2.01, 0.0, 0.0)};
  in.bonds.push_back({1, 0, BondKind::Contact, 0.0, 0.0, 0.0});
  PackEstimate e = estimatePack(in);
  EXPECT_NEAR(e.kTran, 1e6, 1e-6); // k_n and k_s (the bond sticks the shear spring)
  EXPECT_NEAR(e.kRot, 5e5 * 1.005 * 1.005, 1e-6);
}

TEST(PackTimeStep, BondedTouchingPairIsCountedOnce) {
  PackInput in;
  in.particles = {linearDisc(0.0, 0.0, 0.0), linearDisc(1.99, 0.0, 0.0)};
  in.bonds.push_back({0, 1, BondKind::Elastic, 2e6, 0.0, 0.0});
  PackEstimate e = estimatePack(in);
  EXPECT_EQ(e.contacts, 1);
  EXPECT_EQ(e.bonds, 1);
  EXPECT_NEAR(e.kTran, 5e5 + 2e6, 1e-6);
}

TEST(PackTimeStep, WallContactsUseTheWallSprings) {
  PackInput in;
  in.particles = {linearDisc(0.0, 0.99)};
  in.walls.push_back({-5.0, 0.0, 5.0, 0.0, 1e6, 1e6, 0.3});
  PackEstimate e = estimatePack(in);
  EXPECT_EQ(e.wallContacts, 1u);
  EXPECT_NEAR(e.kTran, 1e6, 1e-6);
  in.walls[0].kn = in.walls[0].ks = 0.0; // a zero-stiffness wall carries nothing
  EXPECT_TRUE(std::isinf(estimatePack(in).critical));
  // Hertz: the ball's own G, ν against the wall (mode A: R̃ = R).
  PackInput h;
  h.particles = {hertzSphere(0.0, 59.0, 60.0)};
  h.walls.push_back({-100.0, 0.0, 100.0, 0.0, 0.0, 0.0, 0.0});
  HertzContact c = hertzBallWall(60.0, 2.9e9, 0.2, HertzWallMode::A);
  EXPECT_NEAR(estimatePack(h).kTran, hertzTangentNormalStiffness(c, 1.0), 1.0);
}

TEST(PackTimeStep, DampingLowersTheLimit) {
  PackInput in;
  in.particles = {linearDisc(0.0, 0.0, 0.5, 0.4), linearDisc(1.99, 0.0, 0.5, 0.4)};
  PackEstimate e = estimatePack(in);
  EXPECT_NEAR(e.dampingFactor, 0.845154, 1e-6);
  EXPECT_NEAR(e.critical, kPackFactor * 0.056050 * 0.845154, 1e-6);
}

TEST(PackTimeStep, WithPackTakesTheStricterEstimate) {
  PackInput in;
  in.particles = {linearDisc(0.0, 0.0), linearDisc(1.99, 0.0)};
  PackEstimate pack = estimatePack(in);
  SceneEstimate prior;
  prior.critical = 1.0, prior.safeStep = 0.7, prior.reason = "prior";
  SceneEstimate e = withPack(prior, pack, in, MassConvention::Disk);
  EXPECT_EQ(e.critical, pack.critical);
  EXPECT_EQ(e.safeStep, pack.safeStep);
  EXPECT_EQ(e.reason, "a 1 m linear disk of the starting pack at (0, 0) m: its 1 contact "
                      "(overlap up to 0.01 R) have k_n+k_s 1e+06 N/m in all");
  prior.critical = 0.05;
  EXPECT_EQ(withPack(prior, pack, in, MassConvention::Disk).reason, "prior");
}

} // namespace
} // namespace vbox::stability
