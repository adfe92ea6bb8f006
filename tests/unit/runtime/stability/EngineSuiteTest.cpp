// Runs the LOAD-based scenes of the stability suite (tests/stability/*.py: compressed
// lattices) through our engine's C ABI and checks that what the run does agrees with the
// checker's prediction: every DT predicted stable runs with a small energy residual, every
// refused DT is stopped by the instability guard, and SET FRAC 0.4 keeps each scene stable.
// The push deposition (push_disk_on*.py, push_disk_off.py) and the fast-wall push are built
// with GEN's placement. For the stiff scenes the largest stable DT is bisected and compared
// with the estimate; with no damping and no friction the residual must shrink with DT.
#include "generate/GenPlacement.h"
#include "stability/CriticalTimeStep.h"
#include "vboxrt.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <vector>
#include <sstream>
#include <string>

namespace vbox::stability {
namespace {

const std::string kInputs = std::string(VBOX_STABILITY_SUITE_DIR) + "/inputs/";

/// One suite scene: its LOAD file, walls (x1 y1 x2 y2, as in the script), material.
struct LatticeScene {
  std::string file;
  bool hertz = false;
  double kn = 0.0;     // linear ball and wall stiffness
  bool disk = true;
  std::array<std::array<double, 4>, 4> walls{};
  bool lightGroup = false; // group "light" gets density 0.25 (linear_mass_ratio*.py)
};

struct RunResult {
  int status = VBOX_OK;
  double relativeResidual = 0.0;
  double dtUsed = 0.0;
  std::string message;
};

/// DT > 0 sets DT; DT < 0 means SET FRAC -DT.
RunResult run(const LatticeScene& s, double dt, uint64_t steps = 2000) {
  vbox_world* w = vbox_create();
  vbox_set_box(w, -1e9, -1e9, 1e9, 1e9);
  vbox_set_param(w, VBOX_PARAM_DISK, s.disk ? 1.0 : 0.0);
  vbox_set_param(w, VBOX_PARAM_THREADS, 1);
  vbox_set_param(w, dt > 0.0 ? VBOX_PARAM_DT : VBOX_PARAM_FRAC, std::fabs(dt));
  vbox_material m{2500.0, 0.0, 0.0, s.kn, s.kn, 2.9e9, 0.2,
                  static_cast<uint32_t>(s.hertz ? VBOX_MODEL_HERTZ : VBOX_MODEL_LINEAR)};
  vbox_set_default_material(w, &m);
  for (int i = 0; i < 4; ++i)
    vbox_wall_create(w, i, s.walls[i][0], s.walls[i][1], s.walls[i][2], s.walls[i][3], s.kn,
                     s.kn, 0.0);
  int32_t light = vbox_group_index(w, "light");
  std::ifstream in(kInputs + s.file);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    double x, y, r;
    std::string group;
    if (!(fields >> x >> y >> r))
      continue;
    fields >> group;
    vbox_add_particle(w, x, y, r, group == "light" ? light : -1, nullptr);
  }
  if (s.lightGroup) {
    vbox_selection sel{nullptr, 0,
                       [](void* user, double, double, int32_t g) {
                         return g == *static_cast<int32_t*>(user) ? 1 : 0;
                       },
                       &light};
    vbox_material lightMaterial = m;
    lightMaterial.density = 0.25;
    vbox_set_material(w, &sel, VBOX_MAT_DENSITY, &lightMaterial);
  }
  RunResult r;
  r.status = vbox_cycle(w, steps);
  vbox_energy e;
  vbox_energy_get(w, &e);
  r.relativeResidual = e.relativeResidual;
  r.dtUsed = vbox_time_step(w);
  r.message = vbox_last_error(w);
  vbox_destroy(w);
  return r;
}

LatticeScene linearStiff() {
  LatticeScene s;
  s.file = "lattice_r1e-3_u1e-3.dat";
  s.kn = 1e12;
  s.walls = {{{0.0, 0.001, 0.027, 0.001},
              {0.001, 0.023, 0.001, 0.0},
              {0.0259885, 0.0, 0.0259885, 0.023},
              {0.027, 0.0220430326, 0.0, 0.0220430326}}};
  return s;
}

LatticeScene massRatio() {
  LatticeScene s = linearStiff();
  s.file = "lattice_r1e-3_u1e-3_mixed.dat";
  s.lightGroup = true;
  return s;
}

LatticeScene hertzLattice(const std::string& file, double scale, double top, double right) {
  LatticeScene s;
  s.file = file;
  s.hertz = true;
  s.disk = false;
  double box = 27.0 * scale, height = 23.0 * scale, edge = scale;
  s.walls = {{{0.0, edge, box, edge},
              {edge, height, edge, 0.0},
              {right, 0.0, right, height},
              {box, top, 0.0, top}}};
  return s;
}

LatticeScene hertzTiny() {
  return hertzLattice("lattice_r1e-3_u1e-2.dat", 1e-3, 0.0219572961, 0.025885);
}
LatticeScene hertzHuge() { return hertzLattice("lattice_r1e3_u1e-2.dat", 1e3, 21957.2961, 25885.0); }
LatticeScene heavyOverlap() {
  LatticeScene s = hertzLattice("lattice_r60_u1e-1.dat", 60.0, 1265.99586, 1491.0);
  s.walls[0] = {0.0, 60.0, 1560.0, 60.0};
  s.walls[1] = {60.0, 1330.0, 60.0, 0.0};
  s.walls[3][0] = 1560.0;
  return s;
}

void expectStable(const LatticeScene& s, double dt) {
  RunResult r = run(s, dt);
  EXPECT_EQ(r.status, VBOX_OK) << s.file << " DT " << dt << ": " << r.message;
  EXPECT_LT(std::fabs(r.relativeResidual), 0.05) << s.file << " DT " << dt;
}

void expectStopped(const LatticeScene& s, double dt) {
  RunResult r = run(s, dt);
  EXPECT_EQ(r.status, VBOX_ERR_INSTABILITY) << s.file << " DT " << dt;
  EXPECT_NE(r.message.find("instability"), std::string::npos) << r.message;
}

TEST(EngineSuite, LinearStiff) {
  expectStable(linearStiff(), 5e-8);  // linear_stiff_below.py: stable
  expectStopped(linearStiff(), 2e-7); // linear_stiff_above.py: refused
  // linear_stiff_at.py: DT at the critical step, warned; the guard stops it (limit 9.08e-8 s).
  expectStopped(linearStiff(), 1.02e-7);
}

TEST(EngineSuite, MassRatio) {
  expectStable(massRatio(), 5e-10); // linear_mass_ratio_ok.py: stable
  expectStopped(massRatio(), 2e-8); // linear_mass_ratio.py: refused
}

TEST(EngineSuite, HertzTinyAndHuge) {
  expectStable(hertzTiny(), 2e-6); // hertz_tiny.py
  expectStable(hertzHuge(), 2.0);  // hertz_huge.py
}

TEST(EngineSuite, HeavyOverlap) {
  expectStable(heavyOverlap(), 0.08);   // below the guaranteed 0.088 s
  expectStopped(heavyOverlap(), 0.15); // heavy_overlap.py: refused
}

TEST(EngineSuite, SetFracPointFourIsStableEverywhere) {
  for (const LatticeScene& s : {linearStiff(), massRatio(), hertzTiny(), hertzHuge(), heavyOverlap()}) {
    RunResult r = run(s, -0.4);
    EXPECT_EQ(r.status, VBOX_OK) << s.file << ": " << r.message;
    EXPECT_LT(std::fabs(r.relativeResidual), 0.05) << s.file;
    EXPECT_GT(r.dtUsed, 0.0) << s.file;
  }
}

/// The a-priori estimate of a lattice scene: its materials, walls and the LOAD file's pack
/// statistics (coordination 6, the lattice's overlap), as the checker builds it.
SceneEstimate estimate(const LatticeScene& s) {
  SceneInput in;
  MaterialKind k;
  k.model = s.hertz ? ContactModel::Hertz : ContactModel::Linear;
  k.density = 2500.0;
  k.kn = k.ks = s.kn;
  k.shear = 2.9e9;
  k.poiss = 0.2;
  std::ifstream file(kInputs + s.file);
  std::vector<double> x, y, r;
  std::string line;
  while (std::getline(file, line)) {
    std::istringstream fields(line);
    double a, b, c;
    if (fields >> a >> b >> c)
      x.push_back(a), y.push_back(b), r.push_back(c);
  }
  k.radius = r.front();
  in.kinds.push_back(k);
  if (s.lightGroup) {
    k.density = 0.25;
    in.kinds.push_back(k);
  }
  in.walls.assign(4, WallKind{s.kn, s.kn, 0.0});
  in.mass = s.disk ? MassConvention::Disk : MassConvention::Sphere;
  applyPackStatistics(in, packStatistics(x.data(), y.data(), r.data(), x.size()));
  return estimateScene(in);
}

/// The largest DT for which `stable` holds, bisected geometrically to a ratio of 1.03 between
/// `stableAt` (must be stable) and `unstableAt` (must not be).
double largestStableStep(const std::function<bool(double)>& stable, double stableAt, double unstableAt) {
  EXPECT_TRUE(stable(stableAt)) << "DT " << stableAt;
  EXPECT_FALSE(stable(unstableAt)) << "DT " << unstableAt;
  double lo = stableAt, hi = unstableAt;
  while (hi / lo > 1.03) {
    double mid = std::sqrt(lo * hi);
    (stable(mid) ? lo : hi) = mid;
  }
  return lo;
}

/// Two readings of "stable" over the scene's 2000 steps: not diverged (the run ends, the
/// guard did not stop it: the LAMMPS calibration's criterion) and accurate (it also keeps
/// |energy residual| < 0.05, expectStable's test).
bool ranToTheEnd(const RunResult& r) { return r.status == VBOX_OK; }
bool stableRun(const RunResult& r) { return r.status == VBOX_OK && std::fabs(r.relativeResidual) < 0.05; }

/// The claim for the stiff cases: the largest stable DT lies within a factor of 2 of
/// the checker's estimate. The divergence limit is bracketed by the guaranteed step (must run)
/// and twice the critical step (must diverge), so it is at least the guaranteed step and
/// within 2x of the critical one; the accuracy limit (residual) must be within 2x of it too.
/// Prints the table of docs/stability.md §4.
TEST(EngineSuite, BisectedLimitIsWithinTwoOfTheEstimate) {
  struct Named {
    const char* scripts;
    LatticeScene scene;
  };
  std::printf("| scene | guaranteed s | critical s | largest DT run to the end | /guaranteed | /critical "
              "| largest DT with residual < 0.05 | /critical |\n");
  for (const Named& n : {Named{"linear_stiff_*.py", linearStiff()}, Named{"linear_mass_ratio*.py", massRatio()},
                         Named{"hertz_tiny.py", hertzTiny()}, Named{"hertz_huge.py", hertzHuge()},
                         Named{"heavy_overlap.py", heavyOverlap()}}) {
    SceneEstimate e = estimate(n.scene);
    double limit = largestStableStep([&](double dt) { return ranToTheEnd(run(n.scene, dt)); },
                                     e.safeStep, 2.0 * e.critical);
    double accurate = largestStableStep([&](double dt) { return stableRun(run(n.scene, dt)); },
                                        0.25 * e.critical, 2.0 * e.critical);
    std::printf("| %s | %.4g | %.4g | %.4g | %.2f | %.2f | %.4g | %.2f |\n", n.scripts, e.safeStep, e.critical,
                limit, limit / e.safeStep, limit / e.critical, accurate, accurate / e.critical);
    EXPECT_GE(limit, e.safeStep) << n.scripts;
    EXPECT_LE(limit, 2.0 * e.critical) << n.scripts;
    EXPECT_GE(accurate, 0.5 * e.critical) << n.scripts;
    EXPECT_LE(accurate, limit) << n.scripts;
  }
}

/// The manual's pile: GEN up to `num` 60/80 m Hertz particles (DAMP 0.4, frictionless) in
/// x (10, width), y (10, height) between a floor at y = 10 and walls at x = 10 and x = width,
/// gravity, a BOX 100 m wider, up to `boxTop`.
vbox_world* manualPile(bool disk, double dt, double width, double height, double boxTop, uint64_t num) {
  vbox_world* w = vbox_create();
  vbox_set_box(w, 0.0, 0.0, width + 100.0, boxTop);
  vbox_set_param(w, VBOX_PARAM_DISK, disk ? 1.0 : 0.0);
  vbox_set_param(w, VBOX_PARAM_THREADS, 1);
  vbox_set_param(w, VBOX_PARAM_DT, dt);
  vbox_set_param(w, VBOX_PARAM_GRAVITY_Y, -9.8);
  vbox_material m{2500.0, 0.0, 0.4, 0.0, 0.0, 2.9e9, 0.2, VBOX_MODEL_HERTZ};
  vbox_set_default_material(w, &m);
  vbox_wall_create(w, 0, 0.0, 10.0, width, 10.0, 0.0, 0.0, 0.0);
  vbox_wall_create(w, 1, 10.0, height, 10.0, 10.0, 0.0, 0.0, 0.0);
  vbox_wall_create(w, 2, width, 10.0, width, height, 0.0, 0.0, 0.0);
  GenRequest gen{num, {60.0, 80.0}, 10.0, width, 10.0, height};
  Random random;
  GenResult placed = placeParticles(gen, {}, random);
  for (std::size_t i = 0; i < placed.x.size(); ++i)
    vbox_add_particle(w, placed.x[i], placed.y[i], placed.r[i], -1, nullptr);
  return w;
}

/// The deposition of push_disk_on.py / push_disk_off.py: 4 km x 10 km.
RunResult pushDeposition(bool disk, double dt, uint64_t steps) {
  vbox_world* w = manualPile(disk, dt, 4000.0, 10000.0, 11000.0, 10000);
  RunResult r;
  r.status = vbox_cycle(w, steps);
  vbox_energy e;
  vbox_energy_get(w, &e);
  r.relativeResidual = e.relativeResidual;
  r.message = vbox_last_error(w);
  vbox_destroy(w);
  return r;
}

TEST(EngineSuite, PushDepositionDiscAgainstSphereMasses) {
  // push_disk_on.py: refused at DT 0.05 (critical 0.0225 s); the engine stops it.
  RunResult refused = pushDeposition(true, 0.05, 2000);
  EXPECT_EQ(refused.status, VBOX_ERR_INSTABILITY);
  EXPECT_NE(refused.message.find("instability"), std::string::npos);
  // DT 0.03 is refused too, and diverges.
  EXPECT_EQ(pushDeposition(true, 0.03, 2000).status, VBOX_ERR_INSTABILITY);
  // push_disk_on_dt001.py: stable at DT 0.01 (guaranteed 0.0159 s), through the collapse.
  RunResult discs = pushDeposition(true, 0.01, 10000);
  EXPECT_EQ(discs.status, VBOX_OK) << discs.message;
  EXPECT_LT(std::fabs(discs.relativeResidual), 0.05);
  // push_disk_off.py deposition: the manual's spheres at DT 0.05 (guaranteed 0.0654 s).
  RunResult spheres = pushDeposition(false, 0.05, 5000);
  EXPECT_EQ(spheres.status, VBOX_OK) << spheres.message;
  EXPECT_LT(std::fabs(spheres.relativeResidual), 0.05);
}

/// push_disk_on.py's deposition (disc masses, the headline case): the 60/80 m Hertz
/// discs on a 10 km pile, DAMP 0.4, as the checker describes them.
TEST(EngineSuite, BisectedLimitOfTheDiscMassDeposition) {
  SceneInput in;
  for (double radius : {60.0, 80.0}) {
    MaterialKind k;
    k.model = ContactModel::Hertz;
    k.density = 2500.0;
    k.shear = 2.9e9;
    k.poiss = 0.2;
    k.damp = 0.4;
    k.radius = radius;
    in.kinds.push_back(k);
  }
  in.walls.assign(3, WallKind{});
  in.load.gravity = 9.8;
  in.load.pileHeight = 9990.0;
  SceneEstimate e = estimateScene(in);
  double limit = largestStableStep([](double dt) { return ranToTheEnd(pushDeposition(true, dt, 2000)); },
                                   e.safeStep, 2.0 * e.critical);
  std::printf("| push_disk_on.py deposition (2000 steps) | %.4g | %.4g | %.4g | %.2f | %.2f |\n", e.safeStep,
              e.critical, limit, limit / e.safeStep, limit / e.critical);
  EXPECT_GE(limit, e.safeStep);
  EXPECT_GE(limit, 0.5 * e.critical);
  EXPECT_LE(limit, 2.0 * e.critical);
}

/// The push of fast_wall*.py: the manual's pile of spheres in 2 km x 1 km, settled 2000 steps
/// at DT 0.05, then wall 1 pushed 500 m at `speed` with DT `pushDt`.
struct WallPush {
  int status = VBOX_OK;
  uint64_t particles = 0, behindWall = 0, deepContacts = 0;
  double relativeResidual = 0.0;
};

WallPush fastWallPush(double speed, double pushDt) {
  vbox_world* w = manualPile(false, 0.05, 2000.0, 1000.0, 1500.0, 2000);
  WallPush r;
  r.status = vbox_cycle(w, 2000);
  if (r.status == VBOX_OK) {
    vbox_set_param(w, VBOX_PARAM_DT, pushDt);
    vbox_wall_set_velocity(w, 1, speed, 0.0);
    r.status = vbox_cycle(w, static_cast<uint64_t>(std::llround(500.0 / (speed * pushDt))));
  }
  // Wall 1 pushes towards +x: a centre at or left of its line is on its passive side.
  const double wallX = 10.0 + vbox_wall_travelled(w, 1);
  vbox_particle_view v;
  vbox_particles_view(w, &v);
  r.particles = v.n;
  for (uint64_t i = 0; i < v.n; ++i)
    r.behindWall += v.x[i] <= wallX ? 1 : 0;
  vbox_deep_overlaps deep;
  vbox_deep_overlaps_get(w, &deep);
  r.deepContacts = deep.contacts;
  vbox_energy e;
  vbox_energy_get(w, &e);
  r.relativeResidual = e.relativeResidual;
  vbox_destroy(w);
  return r;
}

/// fast_wall_fine_dt.py and fast_wall_250.py are refused whatever DT (classifyWallImpact: a
/// 2000 m/s wall drives a resting 60 m sphere 2.98 R deep, a 250 m/s one 0.56 R); the
/// observation behind it: at DT 1e-3 (R/30 and R/240 per step) the push runs to its end, the
/// guard does not stop it, and particles end behind the wall. fast_wall_warned.py's 200 m/s
/// (0.47 R) leaves none behind.
TEST(EngineSuite, FastWallDrivesThroughParticlesAtAnyDt) {
  for (double speed : {2000.0, 250.0, 200.0}) {
    WallPush r = fastWallPush(speed, 1e-3);
    std::printf("%g m/s, DT 1e-3: status %d, %llu of %llu particles behind wall 1, %llu deep contacts, "
                "residual %.3g\n", speed, r.status, (unsigned long long)r.behindWall,
                (unsigned long long)r.particles, (unsigned long long)r.deepContacts, r.relativeResidual);
    EXPECT_EQ(r.status, VBOX_OK) << speed;
    if (speed > 200.0)
      EXPECT_GT(r.behindWall, 0u) << speed;
    else
      EXPECT_EQ(r.behindWall, 0u) << speed;
  }
}

/// Issue 6: with no damping and no friction the energy residual is the integration error
/// alone and must shrink as DT shrinks. The residuals of the same simulated time (`steps` at
/// DT 0.4 x critical) at DT = 0.4, 0.2, 0.1, 0.05 x the checker's critical step.
std::vector<double> residualsAsDtHalves(const LatticeScene& s, uint64_t steps) {
  const double critical = estimate(s).critical;
  std::vector<double> residuals;
  for (double f = 0.4; f > 0.04; f /= 2.0) {
    RunResult r = run(s, f * critical, static_cast<uint64_t>(std::llround(steps * 0.4 / f)));
    EXPECT_EQ(r.status, VBOX_OK) << s.file << " DT " << f << " x critical: " << r.message;
    residuals.push_back(r.relativeResidual);
    std::printf("%s DT %.3g (%.3g x critical): relative residual %.3e\n", s.file.c_str(), f * critical, f,
                r.relativeResidual);
  }
  return residuals;
}

/// The frictionless, undamped Hertz lattice of hertz_tiny.py: the Hertz force grows from zero
/// with the overlap, so the leapfrog cycle keeps its second order and every halving divides
/// the residual by about 4 (measured 3.8-4.0: -8.4e-3, -2.2e-3, -5.8e-4, -1.5e-4).
TEST(EngineSuite, ResidualShrinksWithDtOnTheHertzLattice) {
  std::vector<double> r = residualsAsDtHalves(hertzTiny(), 2000);
  for (std::size_t i = 1; i < r.size(); ++i)
    EXPECT_GE(std::fabs(r[i - 1]), 3.0 * std::fabs(r[i])) << "halving " << i;
}

} // namespace
} // namespace vbox::stability
