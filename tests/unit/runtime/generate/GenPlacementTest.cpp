// Tests of runtime/generate/GenPlacement: no overlaps, inside the rectangle, saturation is
// real (no further disk fits), RSA packing fractions, radius draws, existing disks avoided,
// determinism by seed.
#include "generate/GenPlacement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

using namespace vbox;

namespace {

struct Disks {
  std::vector<double> x, y, r;
  void append(const GenResult& g) {
    x.insert(x.end(), g.x.begin(), g.x.end());
    y.insert(y.end(), g.y.begin(), g.y.end());
    r.insert(r.end(), g.r.begin(), g.r.end());
  }
  ExistingDisks view() const { return {x, y, r}; }
};

/// Number of overlapping pairs (centre distance < r1 + r2), by a sweep over x.
std::size_t countOverlaps(const Disks& d) {
  std::vector<std::size_t> order(d.x.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return d.x[a] < d.x[b]; });
  const double rmax = d.r.empty() ? 0 : *std::max_element(d.r.begin(), d.r.end());
  std::size_t overlaps = 0;
  for (std::size_t a = 0; a < order.size(); ++a)
    for (std::size_t b = a + 1; b < order.size(); ++b) {
      const std::size_t i = order[a], j = order[b];
      if (d.x[j] - d.x[i] >= d.r[i] + rmax)
        break;
      const double dx = d.x[i] - d.x[j], dy = d.y[i] - d.y[j], s = d.r[i] + d.r[j];
      overlaps += dx * dx + dy * dy < s * s;
    }
  return overlaps;
}

double diskArea(const GenResult& g) {
  double a = 0;
  for (double r : g.r)
    a += M_PI * r * r;
  return a;
}

GenRequest pushGen() {
  // push.py: GEN NUM 100000 rad discrete 60.0 80.0, x (10.0, 40000.0), y (10.0, 10000.0)
  const GenRequest req{.num = 100000, .radii = {60.0, 80.0}, .xMin = 10.0, .xMax = 40000.0,
      .yMin = 10.0, .yMax = 10000.0};
  return req;
}

} // namespace

TEST(GenPlacement, ValidationErrors) {
  GenRequest req = pushGen();
  EXPECT_FALSE(validateGen(req));
  req.radii = {};
  EXPECT_EQ(validateGen(req)->message, "GEN needs at least one radius after RAD DISCRETE");
  req.radii = {60.0, -80.0};
  EXPECT_EQ(validateGen(req)->message, "GEN radius -80 must be a positive finite number");
  req.radii = {0.0};
  EXPECT_TRUE(validateGen(req));
  req.radii = {NAN};
  EXPECT_TRUE(validateGen(req));
  req = pushGen();
  req.xMax = 5.0;
  EXPECT_EQ(validateGen(req)->message,
            "GEN x (10 5) is empty: the first bound must be below the second");
  req = pushGen();
  req.yMin = INFINITY;
  EXPECT_EQ(validateGen(req)->message, "GEN rectangle bounds must be finite numbers");
  // Radii in km where m were meant: NUM alone is not the limit, the rectangle is too.
  req = pushGen();
  req.radii = {0.06, 0.08};
  EXPECT_FALSE(validateGen(req)); // NUM 100000 caps it
  req.num = 1000000000;
  EXPECT_EQ(validateGen(req)->message, "GEN could make up to 1e+09 particles (more than "
                                       "100000000); lower NUM or check RAD and the rectangle's "
                                       "units");
}

TEST(GenPlacement, PushSceneFillsTheRegionWithoutOverlaps) {
  // NUM 100000 in 40 km × 10 km with radii 60/80 m means "fill the region": far fewer fit.
  const GenRequest req = pushGen();
  Random random;
  const GenResult g = placeParticles(req, {}, random);
  EXPECT_TRUE(g.full);
  EXPECT_LT(g.x.size(), 20000u);
  EXPECT_GT(g.x.size(), 13000u);
  Disks d;
  d.append(g);
  EXPECT_EQ(countOverlaps(d), 0u);
  for (std::size_t i = 0; i < g.x.size(); ++i) {
    ASSERT_GE(g.x[i] - g.r[i], req.xMin);
    ASSERT_LE(g.x[i] + g.r[i], req.xMax);
    ASSERT_GE(g.y[i] - g.r[i], req.yMin);
    ASSERT_LE(g.y[i] + g.r[i], req.yMax);
    ASSERT_TRUE(g.r[i] == 60.0 || g.r[i] == 80.0);
  }
  // Bidisperse RSA to saturation (measured: docs/generation.md).
  const double fraction = diskArea(g) / ((req.xMax - req.xMin) * (req.yMax - req.yMin));
  EXPECT_GT(fraction, 0.54);
  EXPECT_LT(fraction, 0.60);
}

TEST(GenPlacement, SaturationMeansNoFurtherDiskFits) {
  const GenRequest req{.num = 1000000, .radii = {1.0, 1.5}, .xMin = 0.0, .xMax = 60.0,
      .yMin = 0.0, .yMax = 40.0};
  Random random(11);
  const GenResult g = placeParticles(req, {}, random);
  ASSERT_TRUE(g.full);
  Disks d;
  d.append(g);
  EXPECT_EQ(countOverlaps(d), 0u);
  // Probe the valid centre rectangle of the smallest radius on a fine lattice and at random:
  // every probe must overlap a placed disk (a maximal packing).
  Random probe(12345);
  auto fits = [&](double x, double y) {
    for (std::size_t i = 0; i < g.x.size(); ++i) {
      const double dx = x - g.x[i], dy = y - g.y[i], s = 1.0 + g.r[i];
      if (dx * dx + dy * dy < s * s)
        return false;
    }
    return true;
  };
  int free = 0;
  for (int i = 0; i < 200000; ++i)
    free += fits(1.0 + 58.0 * probe.uniform(), 1.0 + 38.0 * probe.uniform());
  for (double x = 1.0; x <= 59.0; x += 0.05)
    for (double y = 1.0; y <= 39.0; y += 0.05)
      free += fits(x, y);
  EXPECT_EQ(free, 0);
}

TEST(GenPlacement, MonodisperseInteriorFractionIsTheRsaJammingLimit) {
  // 2D RSA of equal disks jams at a covered fraction of 0.5470735 (Zhang and Torquato 2013).
  // Measured away from the walls, which order the first layer.
  const GenRequest req{.num = 10000000, .radii = {1.0}, .xMin = 0.0, .xMax = 300.0,
      .yMin = 0.0, .yMax = 300.0};
  Random random(3);
  const GenResult g = placeParticles(req, {}, random);
  ASSERT_TRUE(g.full);
  double covered = 0;
  for (std::size_t i = 0; i < g.x.size(); ++i)
    if (g.x[i] >= 20.0 && g.x[i] < 280.0 && g.y[i] >= 20.0 && g.y[i] < 280.0)
      covered += M_PI;
  const double fraction = covered / (260.0 * 260.0);
  EXPECT_NEAR(fraction, 0.5471, 0.006); // about 3 standard deviations for 12,000 disks
}

TEST(GenPlacement, StopsAtNumAndDrawsRadiiWithEqualChance) {
  GenRequest req = pushGen();
  req.num = 4000; // well below saturation (about 15,000)
  Random random(99);
  const GenResult g = placeParticles(req, {}, random);
  EXPECT_EQ(g.x.size(), 4000u);
  EXPECT_FALSE(g.full);
  const auto small = std::count(g.r.begin(), g.r.end(), 60.0);
  EXPECT_NEAR(static_cast<double>(small), 2000.0, 5 * std::sqrt(1000.0)); // 5 sigma

  // A radius listed twice is drawn twice as often.
  req.radii = {60.0, 60.0, 80.0};
  Random random2(99);
  const GenResult h = placeParticles(req, {}, random2);
  const auto small2 = std::count(h.r.begin(), h.r.end(), 60.0);
  EXPECT_NEAR(static_cast<double>(small2), 4000.0 * 2 / 3, 5 * std::sqrt(4000.0 * 2 / 9));
}

TEST(GenPlacement, NewParticlesAvoidAnExistingPile) {
  // syn_sedimentation: GEN above and into an existing pile; nothing may overlap it.
  const GenRequest pile{.num = 100000, .radii = {60.0, 80.0}, .xMin = 10.0, .xMax = 40000.0,
      .yMin = 10.0, .yMax = 4500.0};
  Random random;
  Disks d;
  d.append(placeParticles(pile, {}, random));
  const std::size_t before = d.x.size();

  const GenRequest sed{.num = 100000, .radii = {60.0, 80.0}, .xMin = 12000.0, .xMax = 40000.0,

      .yMin = 4000.0, .yMax = 6000.0};
  const GenResult g = placeParticles(sed, d.view(), random);
  EXPECT_TRUE(g.full);
  EXPECT_GT(g.x.size(), 1000u);
  d.append(g);
  EXPECT_EQ(countOverlaps(d), 0u);
  EXPECT_EQ(d.x.size(), before + g.x.size());
}

TEST(GenPlacement, AvoidsALargeExistingDisk) {
  // An existing disk much larger than the generated ones (e.g. a LOADed boulder).
  Disks boulder;
  boulder.x = {50.0, 500.0};
  boulder.y = {50.0, 500.0};
  boulder.r = {30.0, 1.0};
  const GenRequest req{.num = 1000000, .radii = {1.0}, .xMin = 0.0, .xMax = 100.0,
      .yMin = 0.0, .yMax = 100.0};
  Random random(5);
  const GenResult g = placeParticles(req, boulder.view(), random);
  EXPECT_TRUE(g.full);
  boulder.append(g);
  EXPECT_EQ(countOverlaps(boulder), 0u);
  // Without the boulder the square holds about 0.55·100²/π = 1750 disks; the boulder takes
  // π·30² of that area.
  EXPECT_GT(g.x.size(), 1100u);
  EXPECT_LT(g.x.size(), 1350u);
}

TEST(GenPlacement, TooLargeRadiusPlacesNothing) {
  GenRequest req{.num = 10, .radii = {6.0}, .xMin = 0.0, .xMax = 10.0,
      .yMin = 0.0, .yMax = 100.0};
  Random random;
  const GenResult g = placeParticles(req, {}, random);
  EXPECT_EQ(g.x.size(), 0u);
  EXPECT_TRUE(g.full);

  req.radii = {6.0, 1.0}; // only the small one fits
  const GenResult h = placeParticles(req, {}, random);
  EXPECT_EQ(h.x.size(), 10u);
  EXPECT_EQ(std::count(h.r.begin(), h.r.end(), 1.0), 10);
}

TEST(GenPlacement, ExactFitWidthIsUsable) {
  // A rectangle exactly one diameter wide: centres on the line x = 1.
  const GenRequest req{.num = 1000, .radii = {1.0}, .xMin = 0.0, .xMax = 2.0,
      .yMin = 0.0, .yMax = 20.0};
  Random random(8);
  const GenResult g = placeParticles(req, {}, random);
  EXPECT_TRUE(g.full);
  EXPECT_GE(g.x.size(), 7u); // 1D RSA of length 18 + 2 with unit gaps: about 0.75·10
  EXPECT_LE(g.x.size(), 10u);
  for (double x : g.x)
    EXPECT_EQ(x, 1.0);
}

TEST(GenPlacement, SameSeedSameResultDifferentSeedDifferent) {
  GenRequest req = pushGen();
  req.xMax = 10000.0;
  Random a(2024), b(2024), c(2025);
  const GenResult ga = placeParticles(req, {}, a);
  const GenResult gb = placeParticles(req, {}, b);
  const GenResult gc = placeParticles(req, {}, c);
  EXPECT_EQ(ga.x, gb.x);
  EXPECT_EQ(ga.y, gb.y);
  EXPECT_EQ(ga.r, gb.r);
  EXPECT_EQ(a.state(), b.state());
  EXPECT_NE(ga.x, gc.x);
  // A second GEN continues the stream: resuming from a saved state repeats it exactly.
  const Random::State saved = a.state();
  GenRequest more = req;
  more.yMin = 10000.0;
  more.yMax = 12000.0;
  const GenResult next1 = placeParticles(more, {}, a);
  Random resumed;
  resumed.setState(saved);
  const GenResult next2 = placeParticles(more, {}, resumed);
  EXPECT_EQ(next1.x, next2.x);
}
