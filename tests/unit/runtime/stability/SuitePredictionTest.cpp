// Checks that the prediction written in each stability-suite script (tests/stability/*.py,
// line "# STABILITY-EXPECT: ...") is what the estimator gives for that script's scene, and
// that no script is left without a check. The scenes are restated here as SceneInput
// (parsing the scripts is the front end's job); LOAD files are read for packStatistics().
#include "stability/CriticalTimeStep.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace vbox::stability {
namespace {

const std::filesystem::path kSuite = VBOX_STABILITY_SUITE_DIR;

/// One run phase of a script: its scene, DT and fastest moving wall.
struct Phase {
  SceneInput scene;
  double dt = 0.0;
  double wallSpeed = 0.0;
};

/// The verdict words of the script's STABILITY-EXPECT line, in order.
std::vector<std::string> expectedVerdicts(const std::string& script) {
  std::ifstream in(kSuite / script);
  std::string line;
  while (std::getline(in, line)) {
    const std::string tag = "# STABILITY-EXPECT:";
    if (line.rfind(tag, 0) != 0)
      continue;
    std::vector<std::string> words;
    std::regex word("\\b(stable|warned|refused)\\b");
    for (auto it = std::sregex_iterator(line.begin(), line.end(), word);
         it != std::sregex_iterator(); ++it)
      words.push_back(it->str());
    return words;
  }
  return {};
}

std::string name(Verdict v) {
  return v == Verdict::Stable ? "stable" : v == Verdict::Warned ? "warned" : "refused";
}

Verdict worse(Verdict a, Verdict b) { return static_cast<int>(a) > static_cast<int>(b) ? a : b; }

/// Reads `x y r [group]` lines (the LOAD format) and returns their pack statistics.
PackStatistics loadStatistics(const std::string& file) {
  std::ifstream in(kSuite / "inputs" / file);
  std::vector<double> x, y, r;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    double a, b, c;
    if (fields >> a >> b >> c)
      x.push_back(a), y.push_back(b), r.push_back(c);
  }
  return packStatistics(x.data(), y.data(), r.data(), x.size());
}

MaterialKind hertz(double radius, double fric, double damp, double density = 2500.0) {
  MaterialKind k;
  k.model = ContactModel::Hertz;
  k.density = density;
  k.shear = 2.9e9;
  k.poiss = 0.2;
  k.radius = radius;
  k.fric = fric;
  k.damp = damp;
  return k;
}

MaterialKind linear(double radius, double kn, double density, double fric, double damp) {
  MaterialKind k;
  k.density = density;
  k.kn = kn;
  k.ks = kn;
  k.radius = radius;
  k.fric = fric;
  k.damp = damp;
  return k;
}

/// The manual's 60/80 m spheres (or discs) on a pile of height h.
Phase pile(MassConvention mass, double h, double fric, double ebmod, double dt) {
  Phase p;
  for (double r : {60.0, 80.0}) {
    MaterialKind k = hertz(r, fric, 0.4);
    k.bondEbmod = k.bondGbmod = ebmod;
    p.scene.kinds.push_back(k);
  }
  p.scene.walls.assign(3, WallKind{0.0, 0.0, fric});
  p.scene.mass = mass;
  p.scene.load.gravity = 9.8;
  p.scene.load.pileHeight = h;
  p.dt = dt;
  return p;
}

/// A LOAD-ed lattice: coordination and overlap from the file.
Phase lattice(const std::string& file, std::vector<MaterialKind> kinds, MassConvention mass,
              double wallKn, double dt) {
  Phase p;
  PackStatistics stats = loadStatistics(file);
  p.scene.kinds = std::move(kinds);
  p.scene.walls.assign(4, WallKind{wallKn, wallKn, 0.0});
  p.scene.mass = mass;
  applyPackStatistics(p.scene, stats);
  p.dt = dt;
  return p;
}

std::map<std::string, std::function<std::vector<Phase>()>> suite() {
  using M = MassConvention;
  std::map<std::string, std::function<std::vector<Phase>()>> s;
  s["push_disk_on.py"] = [] { return std::vector{pile(M::Disk, 9990, 0, 0, 0.05)}; };
  s["push_disk_on_dt001.py"] = [] { return std::vector{pile(M::Disk, 9990, 0, 0, 0.01)}; };
  s["push_disk_off.py"] = [] {
    return std::vector{pile(M::Sphere, 9990, 0, 0, 0.05), pile(M::Sphere, 3990, 0.3, 2e8, 0.05)};
  };
  for (auto [file, dt] : {std::pair{"linear_stiff_below.py", 5e-8},
                          std::pair{"linear_stiff_near.py", 9e-8},
                          std::pair{"linear_stiff_at.py", 1.02e-7},
                          std::pair{"linear_stiff_above.py", 2e-7}})
    s[file] = [dt] {
      return std::vector{lattice("lattice_r1e-3_u1e-3.dat", {linear(1e-3, 1e12, 2500, 0, 0)},
                                 M::Disk, 1e12, dt)};
    };
  for (auto [file, dt] : {std::pair{"linear_mass_ratio.py", 2e-8},
                          std::pair{"linear_mass_ratio_ok.py", 5e-10}})
    s[file] = [dt] {
      return std::vector{lattice("lattice_r1e-3_u1e-3_mixed.dat",
                                 {linear(1e-3, 1e12, 2500, 0, 0), linear(1e-3, 1e12, 0.25, 0, 0)},
                                 M::Disk, 1e12, dt)};
    };
  s["hertz_tiny.py"] = [] {
    return std::vector{lattice("lattice_r1e-3_u1e-2.dat", {hertz(1e-3, 0, 0)}, M::Sphere, 0, 2e-6)};
  };
  s["hertz_huge.py"] = [] {
    return std::vector{lattice("lattice_r1e3_u1e-2.dat", {hertz(1e3, 0, 0)}, M::Sphere, 0, 2.0)};
  };
  s["heavy_overlap.py"] = [] {
    return std::vector{lattice("lattice_r60_u1e-1.dat", {hertz(60, 0, 0)}, M::Sphere, 0, 0.15)};
  };
  struct FastWall {
    const char* file;
    double speed, pushDt;
  };
  for (FastWall f : {FastWall{"fast_wall.py", 2000.0, 0.05}, FastWall{"fast_wall_fine_dt.py", 2000.0, 1e-3},
                     FastWall{"fast_wall_250.py", 250.0, 1e-3}, FastWall{"fast_wall_warned.py", 200.0, 0.05}})
    s[f.file] = [f] {
      Phase settle = pile(M::Sphere, 990, 0, 0, 0.05);
      Phase push = settle;
      push.scene.load.impactSpeed = f.speed;
      push.wallSpeed = f.speed;
      push.dt = f.pushDt;
      return std::vector{settle, push};
    };
  s["damp0_fric0.py"] = [] {
    Phase p;
    p.scene.kinds = {linear(0.4, 1e9, 2500, 0, 0), linear(0.5, 1e9, 2500, 0, 0)};
    p.scene.walls.assign(3, WallKind{1e9, 1e9, 0.0});
    p.scene.load.gravity = 9.8;
    p.scene.load.pileHeight = 30.0;
    p.dt = 5e-4;
    return std::vector{p};
  };
  for (const char* file : {"bonds_zero_strength.py", "bonds_enormous_strength.py"})
    s[file] = [] {
      return std::vector{pile(M::Sphere, 1990, 0, 0, 0.05), pile(M::Sphere, 990, 0.3, 2e8, 0.05)};
    };
  s["detachment_layer.py"] = [] {
    Phase bonded = pile(M::Sphere, 1990, 0.3, 2e8, 0.05);
    for (double r : {60.0, 80.0})
      bonded.scene.kinds.push_back(hertz(r, 0.0, 0.4, 2200.0)); // the unbonded layer
    return std::vector{pile(M::Sphere, 2490, 0, 0, 0.05), bonded};
  };
  s["leave_box.py"] = [] {
    Phase p = pile(M::Sphere, 990, 0, 0, 0.05);
    p.scene.walls.resize(1);
    p.scene.load.impactSpeed = 300.0; // counting the thrown group, as a checker may
    return std::vector{p};
  };
  s["million.py"] = [] {
    Phase p = pile(M::Sphere, 6990, 0, 0, 5e-3);
    p.scene.kinds[0].radius = 6.0;
    p.scene.kinds[1].radius = 8.0;
    return std::vector{p};
  };
  return s;
}

TEST(Suite, EveryScriptHasAPredictionThatTheEstimatorGives) {
  auto table = suite();
  std::size_t scripts = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kSuite)) {
    if (entry.path().extension() != ".py")
      continue;
    ++scripts;
    std::string file = entry.path().filename().string();
    ASSERT_TRUE(table.count(file)) << file << " has no entry in SuitePredictionTest";
    std::vector<std::string> expected = expectedVerdicts(file);
    ASSERT_FALSE(expected.empty()) << file << " has no STABILITY-EXPECT line";
    std::vector<Phase> phases = table[file]();
    // One verdict word per phase, or one word for the worst phase.
    Verdict worst = Verdict::Stable;
    std::vector<std::string> got;
    for (const Phase& p : phases) {
      SceneEstimate e = estimateScene(p.scene);
      Verdict v = classifyTimeStep(p.dt, e);
      if (p.wallSpeed > 0.0) {
        double rMin = p.scene.kinds[0].radius;
        for (const MaterialKind& k : p.scene.kinds)
          rMin = std::min(rMin, k.radius);
        v = worse(v, classifyWallSpeed(p.wallSpeed, p.dt, rMin));
        v = worse(v, classifyWallImpact(wallImpact(p.scene, p.scene.walls.front(), p.wallSpeed)));
      }
      worst = worse(worst, v);
      got.push_back(name(v));
    }
    if (expected.size() == phases.size() && expected.size() > 1)
      EXPECT_EQ(got, expected) << file;
    else
      EXPECT_EQ(name(worst), expected.front()) << file;
  }
  EXPECT_EQ(scripts, table.size());
}

TEST(Suite, LoadFilesAreCompressedTriangularLattices) {
  PackStatistics s = loadStatistics("lattice_r60_u1e-1.dat");
  EXPECT_EQ(s.particles, 144u);
  EXPECT_EQ(s.maxCoordination, 6);
  EXPECT_NEAR(s.maxOverlapRatio, 0.1, 1e-9);
}

} // namespace
} // namespace vbox::stability
