// Tests of runtime/stability/CriticalTimeStep.h against PHYSICS.md §12 V2, V3, V10 and the
// manual's push scene (PHYSICS §9: LAMMPS-measured limits for disc and sphere masses).
#include "stability/CriticalTimeStep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace vbox::stability {
namespace {

constexpr double kG = 2.9e9, kNu = 0.2, kRho = 2500.0;

double rel(double got, double want) { return std::fabs(got - want) / std::fabs(want); }

TEST(ParticleMass, DiskAndSphereConventions) {
  MassProperties d = particleMass(0.5, 2500.0, MassConvention::Disk);
  EXPECT_LT(rel(d.mass, 1963.495408), 1e-9); // V2
  EXPECT_DOUBLE_EQ(d.inertia, 0.5 * d.mass * 0.25);
  MassProperties s = particleMass(70.0, 2500.0, MassConvention::Sphere);
  EXPECT_LT(rel(s.mass, 3.591888e9), 1e-6); // V3
  EXPECT_DOUBLE_EQ(s.inertia, 0.4 * s.mass * 4900.0);
  // Sphere over disc mass is 4R/3: 80 for R = 60 m (PHYSICS §9).
  EXPECT_NEAR(particleMass(60, kRho, MassConvention::Sphere).mass /
                  particleMass(60, kRho, MassConvention::Disk).mass,
              80.0, 1e-9);
}

TEST(Rayleigh, V10) {
  EXPECT_NEAR(rayleighTimeStep(60, kRho, kG, kNu), 0.192488, 5e-7);
  EXPECT_NEAR(rayleighTimeStep(70, kRho, kG, kNu), 0.224569, 5e-7);
  EXPECT_NEAR(rayleighTimeStep(80, kRho, kG, kNu), 0.256650, 5e-7);
}

TEST(Linear, SeriesStiffnessAndV2CriticalSteps) {
  EXPECT_DOUBLE_EQ(seriesStiffness(1e4, 1e4), 5e3);
  EXPECT_DOUBLE_EQ(seriesStiffness(1e4, 0.0), 0.0); // BOX kn=0e10 walls carry nothing
  MassProperties m = particleMass(0.5, 2500.0, MassConvention::Disk);
  StiffnessSum ball;
  addContactStiffness(ball, 1e4, 0.0, 0.5);
  EXPECT_NEAR(particleCriticalStep(m.mass, m.inertia, ball), 0.443113, 5e-7);

  // Two free balls, one contact K = 5000: the guaranteed bound √2·√(m/K) is the exact
  // 1-DOF bound 2√(m*/K) of the pair.
  SceneInput two;
  two.kinds.push_back({ContactModel::Linear, 2500.0, 1e4, 1e4, 0, 0, 0.5, 0.0});
  two.coordination = 1;
  SceneEstimate e = estimateScene(two);
  EXPECT_NEAR(e.safeStep, 0.886227, 5e-7);
  EXPECT_NEAR(e.pfcStep, std::sqrt(m.mass / 5000.0), 1e-12);
  EXPECT_DOUBLE_EQ(e.critical, kPackFactor * e.pfcStep);
  EXPECT_EQ(e.limit, StepLimit::Translation);
}

/// Largest stable Δt of the leapfrog oscillator m = k = 1 with Cundall local damping α.
double dampedOscillatorLimit(double alpha) {
  double lo = 0.5, hi = 3.0;
  while (hi - lo > 1e-5) {
    double dt = 0.5 * (lo + hi), x = 1.0, v = 0.0;
    bool bounded = true;
    for (int n = 0; n < 4000 && bounded; ++n) {
      double f = -x;
      f -= alpha * std::fabs(f) * ((v > 0.0) - (v < 0.0));
      v += f * dt;
      x += v * dt;
      bounded = std::fabs(x) < 1e6;
    }
    (bounded && std::fabs(x) < 10.0 ? lo : hi) = dt;
  }
  return lo;
}

TEST(LocalDamping, LowersTheLimitByOneOverSqrtOnePlusAlpha) {
  EXPECT_DOUBLE_EQ(localDampingFactor(0.0), 1.0);
  for (double alpha : {0.2, 0.4, 0.7})
    EXPECT_NEAR(dampedOscillatorLimit(alpha), 2.0 * localDampingFactor(alpha), 2e-3)
        << "alpha " << alpha;
}

TEST(Linear, RotationUsesShearLever) {
  StiffnessSum s;
  addContactStiffness(s, 0.0, 2.0, 3.0, 1.0);
  EXPECT_DOUBLE_EQ(s.kTran, 2.0);
  EXPECT_DOUBLE_EQ(s.kRot, 19.0);
  EXPECT_DOUBLE_EQ(particleCriticalStep(2.0, 19.0, s), 1.0);
  EXPECT_TRUE(std::isinf(particleCriticalStep(1.0, 1.0, StiffnessSum{})));
}

TEST(Hertz, V3CoefficientsAndMindlin) {
  HertzContact same = hertzBallBall(70, kG, kNu, 70, kG, kNu);
  EXPECT_LT(rel(same.hn, 2.859439e10), 1e-6);
  HertzContact mixed = hertzBallBall(60, kG, kNu, 80, kG, kNu);
  EXPECT_LT(rel(mixed.rTilde, 68.571429), 1e-7);
  EXPECT_LT(rel(mixed.hn, 2.830110e10), 1e-6);
  // V3: R = 70 spheres, at F_max/2 the Mindlin stiffness is 2.400339e10 N/m.
  EXPECT_LT(rel(hertzShearStiffness(same, 1.427151e10 / 2), 2.400339e10), 1e-6);
  // The tangent normal stiffness at the overlap of a force F is 1.5·hn^{2/3}·F^{1/3}.
  double f = 3.0e10;
  double u = hertzOverlapAtForce(same, f);
  EXPECT_LT(rel(same.hn * std::pow(u, 1.5), f), 1e-12);
  EXPECT_LT(rel(hertzTangentNormalStiffness(same, u), 1.5 * std::cbrt(same.hn * same.hn * f)),
            1e-12);
}

TEST(Hertz, V4WallModes) {
  EXPECT_LT(rel(hertzBallWall(70, kG, kNu, HertzWallMode::A).hn, 2.859439e10), 1e-6);
  EXPECT_LT(rel(hertzBallWall(70, kG, kNu, HertzWallMode::B).hn, 8.087714e10), 1e-6);
  HertzContact c = hertzBallWall(70, kG, kNu, HertzWallMode::C);
  EXPECT_DOUBLE_EQ(c.rTilde, 140.0);
  EXPECT_LT(rel(c.hn, hertzBallWall(70, kG, kNu).hn * std::sqrt(2.0)), 1e-12);
  // V4 static overlap of a 70 m sphere under its weight 3.520050e10 N, option A.
  EXPECT_NEAR(hertzOverlapAtForce(hertzBallWall(70, kG, kNu), 3.520050e10), 1.148626, 5e-6);
}

TEST(Hertz, V10LoadedWallContactTable) {
  MassProperties m = particleMass(60, kRho, MassConvention::Sphere);
  HertzContact wall = hertzBallWall(60, kG, kNu);
  double weight = m.mass * 9.8;
  struct Row { double n, overlap, k, step; };
  for (Row r : {Row{1, 0.8884, 3.7428e10, 0.24583}, Row{10, 4.1235, 8.0637e10, 0.16748},
                Row{30, 8.5773, 1.1630e11, 0.13946}}) {
    double u = hertzOverlapAtForce(wall, r.n * weight);
    double k = hertzTangentNormalStiffness(wall, u);
    StiffnessSum s;
    addContactStiffness(s, k, 0.0, 60.0);
    EXPECT_LT(rel(u, r.overlap), 1e-4) << "N=" << r.n;
    EXPECT_LT(rel(k, r.k), 1e-4) << "N=" << r.n;
    EXPECT_LT(rel(particleCriticalStep(m.mass, m.inertia, s), r.step), 1e-4) << "N=" << r.n;
  }
}

/// The manual's push scene (chapter 3): Hertz 60/80 m, G 2.9e9, ν 0.2, ρ 2500, GEN region
/// y 10..10000, three walls with kn 0, DT 0.05.
SceneInput pushScene(MassConvention mass, double fric, double ebmod, double damp = 0.4) {
  SceneInput s;
  for (double r : {60.0, 80.0}) {
    MaterialKind k;
    k.model = ContactModel::Hertz;
    k.density = kRho;
    k.shear = kG;
    k.poiss = kNu;
    k.radius = r;
    k.fric = fric;
    k.damp = damp;
    k.bondEbmod = ebmod;
    k.bondGbmod = ebmod;
    s.kinds.push_back(k);
  }
  s.walls.assign(3, WallKind{0.0, 0.0, fric});
  s.mass = mass;
  s.load.gravity = 9.8;
  s.load.pileHeight = 10000.0 - 10.0;
  return s;
}

TEST(Scene, PushWithSpheresIsStableWithMargin) {
  SceneEstimate e = estimateScene(pushScene(MassConvention::Sphere, 0.0, 0.0));
  EXPECT_EQ(classifyTimeStep(0.05, e), Verdict::Stable) << e.reason;
  EXPECT_LT(0.05, 0.8 * e.safeStep); // 20 % under the guaranteed bound
  EXPECT_EQ(e.kind, 0u);             // the 60 m particles are the lighter, stiffer ones
  EXPECT_EQ(classifyTimeStep(5.0, e), Verdict::Refused);
  // The Rayleigh step is reported but does not set the limit.
  EXPECT_NEAR(e.rayleigh, 0.192488, 5e-7);
  // Bonded phase after DEL above 4 km, fric 0.3, ebmod = gbmod = 2e8: the manual runs it at
  // DT 0.05, so it must not be refused (LAMMPS puts the undamped limit of this pile near
  // 0.086 s; with DAMP 0.4 about 0.072 s).
  SceneInput bonded = pushScene(MassConvention::Sphere, 0.3, 2e8);
  bonded.load.pileHeight = 4000.0 - 10.0;
  EXPECT_NE(classifyTimeStep(0.05, estimateScene(bonded)), Verdict::Refused);
}

TEST(Scene, PushWithDiscMassesIsRefused) {
  // LAMMPS (PHYSICS §9): DT 0.05, 0.03, 0.02 diverge within 100 steps; 0.01 is stable.
  SceneInput disks = pushScene(MassConvention::Disk, 0.0, 0.0);
  SceneEstimate e = estimateScene(disks);
  EXPECT_EQ(classifyTimeStep(0.05, e), Verdict::Refused) << e.reason;
  EXPECT_EQ(classifyTimeStep(0.03, e), Verdict::Refused);
  EXPECT_NE(classifyTimeStep(0.02, e), Verdict::Stable);
  EXPECT_EQ(classifyTimeStep(0.01, e), Verdict::Stable);
  EXPECT_EQ(e.label, "60 m Hertz disks (disc masses are 80x lighter than spheres)");
  TimeStepAdvice advice = adviseTimeStep(disks, 0.05);
  EXPECT_EQ(advice.verdict, Verdict::Refused);
  EXPECT_DOUBLE_EQ(advice.suggestedDt, 0.01);
  EXPECT_NEAR(e.critical, 0.0225227, 5e-7);
  EXPECT_EQ(advice.message, "DT 0.05 s exceeds the critical time step 0.0225 s of 60 m Hertz "
                            "disks (disc masses are 80x lighter than spheres); use SET DT 0.01 "
                            "or SET disk off");
  EXPECT_TRUE(adviseTimeStep(disks, 0.01).message.empty());
}

TEST(Scene, RoundStepDown) {
  EXPECT_DOUBLE_EQ(roundStepDown(0.0159), 0.01);
  EXPECT_DOUBLE_EQ(roundStepDown(0.0654), 0.06);
  EXPECT_DOUBLE_EQ(roundStepDown(0.02), 0.02);
  EXPECT_DOUBLE_EQ(roundStepDown(7.2e-8), 7e-8);
  EXPECT_DOUBLE_EQ(roundStepDown(1000.0), 1000.0);
}

TEST(Scene, PileForceIsLoveWeberMeanPlusOwnWeight) {
  SceneInput s = pushScene(MassConvention::Sphere, 0.0, 0.0);
  s.kinds.pop_back();
  double w = particleMass(60, kRho, MassConvention::Sphere).mass * 9.8;
  // f = 2·m·g·H/(Z·R) + m·g for one material.
  EXPECT_LT(rel(pileContactForce(s, 0), w * (2.0 * 9990.0 / (4.0 * 60.0) + 1.0)), 1e-12);
  s.load.pileHeight = 0.0;
  EXPECT_LT(rel(pileContactForce(s, 0), w), 1e-12);
}

TEST(Scene, NoStiffnessMeansNoLimit) {
  SceneInput s;
  s.kinds.push_back({ContactModel::Hertz, kRho, 0, 0, kG, kNu, 60.0, 0.0});
  SceneEstimate e = estimateScene(s); // no gravity, no impact: Hertz contacts carry nothing
  EXPECT_TRUE(std::isinf(e.critical));
  EXPECT_EQ(classifyTimeStep(1.0, e), Verdict::Stable);
  s.load.impactSpeed = 2.0; // a 2 m/s wall loads it
  EXPECT_TRUE(std::isfinite(estimateScene(s).critical));
}

TEST(Pack, TriangularLatticeHasSixContactsInside) {
  // 5 x 5 triangular lattice of R = 1 at spacing 1.98 (overlap 0.02 R).
  std::vector<double> x, y, r;
  for (int row = 0; row < 5; ++row)
    for (int col = 0; col < 5; ++col) {
      x.push_back(1.98 * (col + 0.5 * (row % 2)));
      y.push_back(1.98 * std::sqrt(3.0) / 2.0 * row);
      r.push_back(1.0);
    }
  PackStatistics s = packStatistics(x.data(), y.data(), r.data(), x.size());
  EXPECT_EQ(s.particles, 25u);
  EXPECT_EQ(s.maxCoordination, 6);
  // Rows of 5 give 4 horizontal pairs x 5 rows + 4 gaps x 9 diagonal pairs.
  EXPECT_EQ(s.contacts, 56u);
  EXPECT_NEAR(s.maxOverlapRatio, 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(s.meanCoordination, 2.0 * 56 / 25);
  EXPECT_EQ(packStatistics(x.data(), y.data(), r.data(), 0).contacts, 0u);
}

TEST(Walls, SpeedPerStepAgainstRadius) {
  EXPECT_EQ(classifyWallSpeed(2.0, 0.05, 60.0), Verdict::Stable);    // the manual: 0.1 m/step
  EXPECT_EQ(classifyWallSpeed(200.0, 0.05, 60.0), Verdict::Warned);  // 10 m/step
  EXPECT_EQ(classifyWallSpeed(-1200.0, 0.05, 60.0), Verdict::Refused); // one radius per step
}

/// Johnson's impact of a wall on a resting particle (fast_wall*.py): 60 m Hertz spheres of the
/// manual, and 1 mm linear discs against a KN 1e12 wall (k 5e11 N/m, m 7.854e-3 kg).
TEST(Walls, ImpactDepthAgainstRadius) {
  SceneInput scene;
  scene.mass = MassConvention::Sphere;
  MaterialKind k;
  k.model = ContactModel::Hertz;
  k.density = 2500.0;
  k.shear = 2.9e9;
  k.poiss = 0.2;
  for (double r : {80.0, 60.0}) {
    k.radius = r;
    scene.kinds.push_back(k);
  }
  const WallKind wall;
  // Spheres: δ/R = (5mv²/(4h_n))^{2/5}/R does not depend on R (m ∝ R³, h_n ∝ √R).
  EXPECT_NEAR(wallImpact(scene, wall, 2000.0).overlapRatio, 2.979249, 1e-6);
  EXPECT_EQ(classifyWallImpact(wallImpact(scene, wall, 2000.0)), Verdict::Refused);
  EXPECT_NEAR(wallImpact(scene, wall, -300.0).overlapRatio, 0.653100, 1e-6);
  EXPECT_EQ(classifyWallImpact(wallImpact(scene, wall, 250.0)), Verdict::Refused); // 0.56 R
  EXPECT_NEAR(wallImpact(scene, wall, 200.0).overlapRatio, 0.472179, 1e-6);
  EXPECT_EQ(classifyWallImpact(wallImpact(scene, wall, 200.0)), Verdict::Warned);
  EXPECT_EQ(classifyWallImpact(wallImpact(scene, wall, 50.0)), Verdict::Stable); // 0.16 R
  EXPECT_EQ(classifyWallImpact(wallImpact(scene, wall, 2.0)), Verdict::Stable);  // the manual
  // Discs are lighter: at R = 60 m, 0.516 R; the smaller kind is driven deeper (δ/R ∝ R^{-2/5}).
  scene.mass = MassConvention::Disk;
  WallImpact disc = wallImpact(scene, wall, 2000.0);
  EXPECT_NEAR(disc.overlapRatio, 0.516263, 1e-6);
  EXPECT_EQ(disc.radius, 60.0);

  SceneInput lin;
  MaterialKind l;
  l.density = 2500.0;
  l.kn = l.ks = 1e12;
  l.radius = 1e-3;
  lin.kinds.push_back(l);
  EXPECT_NEAR(wallImpact(lin, WallKind{1e12, 1e12, 0.0}, 1000.0).overlapRatio, 0.1253314, 1e-6);
  EXPECT_EQ(wallImpact(lin, WallKind{}, 1000.0).overlapRatio, 0.0); // a kn-0 wall carries no force
  EXPECT_EQ(wallImpact(scene, wall, 0.0).overlapRatio, 0.0);
}

} // namespace
} // namespace vbox::stability
