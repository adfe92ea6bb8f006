// Tests of runtime/select/Selector: RANGE terms, boundary rules, validation, AND/OR order.
#include "select/Selector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

using namespace vbox;

namespace {

Selector yBand(double lo, double hi) {
  Selector s;
  EXPECT_FALSE(s.addBox(std::nullopt, Interval{lo, hi}));
  return s;
}

Selector quad(const double (&x)[4], const double (&y)[4]) {
  Selector s;
  auto err = s.addQuad(x, y);
  EXPECT_FALSE(err) << err->message;
  return s;
}

} // namespace

TEST(Selector, EmptySelectsEverything) {
  Selector s;
  EXPECT_TRUE(s.empty());
  EXPECT_TRUE(s.contains(-1e300, 1e300, kNoGroup));
  std::vector<double> x{1, 2, 3}, y{4, 5, 6};
  std::vector<std::int32_t> g{0, kNoGroup, 2};
  std::vector<std::size_t> out{99};
  s.select(x, y, g, out);
  EXPECT_EQ(out, (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(s.str(), "all");
}

TEST(Selector, AdjacentStrataPartitionTheLine) {
  // The manual colours strata with PROP COLOR ... RANGE y 0 500, y 500 1000, ...: with
  // half-open intervals a particle exactly on 500 is in the upper stratum only.
  Selector lower = yBand(0.0, 500.0), upper = yBand(500.0, 1000.0);
  EXPECT_TRUE(lower.contains(0.0, 0.0, kNoGroup));
  EXPECT_TRUE(lower.contains(0.0, 499.99999999999994, kNoGroup));
  EXPECT_FALSE(lower.contains(0.0, 500.0, kNoGroup));
  EXPECT_TRUE(upper.contains(0.0, 500.0, kNoGroup));
  EXPECT_FALSE(upper.contains(0.0, 1000.0, kNoGroup));
  EXPECT_FALSE(lower.contains(0.0, -1e-300, kNoGroup));

  std::vector<Selector> strata;
  for (int k = 0; k < 9; ++k)
    strata.push_back(yBand(500.0 * k, 500.0 * (k + 1)));
  for (int i = 0; i <= 4499 * 4; ++i) {
    const double y = i * 0.25;
    int count = 0;
    for (const Selector& s : strata)
      count += s.contains(123.0, y, kNoGroup);
    ASSERT_EQ(count, 1) << "y = " << y;
  }
}

TEST(Selector, RectangleNeedsBothIntervals) {
  Selector s;
  ASSERT_FALSE(s.addBox(Interval{1.0, 10.0}, Interval{1.0, 10.0}));
  EXPECT_TRUE(s.contains(1.0, 1.0, kNoGroup));
  EXPECT_TRUE(s.contains(9.5, 9.5, kNoGroup));
  EXPECT_FALSE(s.contains(9.5, 10.0, kNoGroup));
  EXPECT_FALSE(s.contains(10.0, 5.0, kNoGroup));
  EXPECT_FALSE(s.contains(0.5, 5.0, kNoGroup));
  EXPECT_EQ(s.str(), "x [1, 10) y [1, 10)");
}

TEST(Selector, IntervalErrors) {
  Selector s;
  auto reversed = s.addBox(std::nullopt, Interval{500.0, 0.0});
  ASSERT_TRUE(reversed);
  EXPECT_EQ(reversed->message, "range y (500 0) is empty: the first bound must be below the "
                               "second (intervals are [min, max))");
  auto same = s.addBox(Interval{3.0, 3.0}, std::nullopt);
  ASSERT_TRUE(same);
  EXPECT_NE(same->message.find("range x (3 3) is empty"), std::string::npos);
  auto nan = s.addBox(Interval{std::nan(""), 3.0}, std::nullopt);
  ASSERT_TRUE(nan);
  EXPECT_EQ(nan->message, "range x bounds must be finite numbers");
  auto none = s.addBox(std::nullopt, std::nullopt);
  ASSERT_TRUE(none);
  EXPECT_TRUE(s.empty());
}

TEST(Selector, P4FaultZoneOfPreStruct) {
  // pre_struct.py: PROP GROUP struct1 RANGE P4 (4000 0) (4500 0) (10500 4000) (10000 4000)
  Selector s = quad({4000.0, 4500.0, 10500.0, 10000.0}, {0.0, 0.0, 4000.0, 4000.0});
  EXPECT_TRUE(s.contains(7250.0, 2000.0, kNoGroup));  // centre of the parallelogram
  EXPECT_TRUE(s.contains(4200.0, 10.0, kNoGroup));
  EXPECT_FALSE(s.contains(4020.0, 100.0, kNoGroup));  // left of the slanted edge
  EXPECT_FALSE(s.contains(4600.0, 10.0, kNoGroup));
  EXPECT_TRUE(s.contains(4000.0, 0.0, kNoGroup));     // bottom-left corner: inside
  EXPECT_FALSE(s.contains(4500.0, 0.0, kNoGroup));    // bottom-right corner: outside
  EXPECT_FALSE(s.contains(10250.0, 4000.0, kNoGroup)); // top edge: outside
  EXPECT_TRUE(s.contains(4250.0, 0.0, kNoGroup));     // bottom edge: inside
}

TEST(Selector, P4ManualExampleAndPalaeohighTriangle) {
  // Chapter 6: P4 (2e-2 0) (3e-2 0) (1e-2 2e-2) (1e-2 1e-2), convex, counter-clockwise.
  Selector m = quad({2e-2, 3e-2, 1e-2, 1e-2}, {0.0, 0.0, 2e-2, 1e-2});
  EXPECT_TRUE(m.contains(1.5e-2, 1.2e-2, kNoGroup));
  EXPECT_TRUE(m.contains(2.5e-2, 0.2e-2, kNoGroup));
  EXPECT_FALSE(m.contains(1.2e-2, 0.2e-2, kNoGroup));
  EXPECT_FALSE(m.contains(2.5e-2, 1.5e-2, kNoGroup));

  // palaeohigh.py: P4 (10000 0) (12000 0) (15000 0) (12500 1500): three collinear vertices,
  // a triangle written with four points. It must be accepted.
  Selector t = quad({10000.0, 12000.0, 15000.0, 12500.0}, {0.0, 0.0, 0.0, 1500.0});
  EXPECT_TRUE(t.contains(12500.0, 1000.0, kNoGroup));
  EXPECT_TRUE(t.contains(11000.0, 100.0, kNoGroup));
  EXPECT_FALSE(t.contains(12500.0, 1600.0, kNoGroup));
  EXPECT_FALSE(t.contains(10500.0, 600.0, kNoGroup)); // above the left slope (y = 0.6 x - 6000)
  EXPECT_FALSE(t.contains(12500.0, -1.0, kNoGroup));
}

TEST(Selector, P4ConcaveQuadIsAccepted) {
  // An arrow head: (0 0) (4 2) (0 4) (1 2); the notch point (1 2) is a reflex vertex.
  Selector s = quad({0.0, 4.0, 0.0, 1.0}, {0.0, 2.0, 4.0, 2.0});
  EXPECT_TRUE(s.contains(2.0, 2.0, kNoGroup));
  EXPECT_FALSE(s.contains(0.5, 2.0, kNoGroup)); // inside the notch
  EXPECT_TRUE(s.contains(1.0, 1.0, kNoGroup));
}

TEST(Selector, P4ErrorsAreReportedNotFlipped) {
  const double cwX[4] = {4000.0, 10000.0, 10500.0, 4500.0};
  const double cwY[4] = {0.0, 4000.0, 4000.0, 0.0};
  auto cw = validateQuad(cwX, cwY);
  ASSERT_TRUE(cw);
  EXPECT_EQ(cw->message, "P4 vertices are in clockwise order; RANGE P4 needs them counter-"
                         "clockwise: write (4000 0) (4500 0) (10500 4000) (10000 4000)");

  const double bowX[4] = {0.0, 1.0, 1.0, 0.0}, bowY[4] = {0.0, 1.0, 0.0, 1.0};
  auto bow = validateQuad(bowX, bowY);
  ASSERT_TRUE(bow);
  EXPECT_EQ(bow->message, "P4 is self-intersecting (edges 1-2 and 3-4 meet); give the four "
                          "corners in counter-clockwise order around the region");

  // A vertex folding back onto an edge is a self-touching, not a region.
  const double foldX[4] = {0.0, 2.0, 1.0, 1.0}, foldY[4] = {0.0, 0.0, 0.0, 1.0};
  ASSERT_TRUE(validateQuad(foldX, foldY));

  const double lineX[4] = {0.0, 1.0, 2.0, 3.0}, lineY[4] = {0.0, 1.0, 2.0, 3.0};
  auto line = validateQuad(lineX, lineY);
  ASSERT_TRUE(line);
  EXPECT_NE(line->message.find("self-intersecting"), std::string::npos);

  const double infX[4] = {0.0, 1.0, INFINITY, 0.0}, infY[4] = {0.0, 0.0, 1.0, 1.0};
  auto inf = validateQuad(infX, infY);
  ASSERT_TRUE(inf);
  EXPECT_EQ(inf->message, "P4 vertex 3 is not a finite point");

  Selector s;
  EXPECT_TRUE(s.addQuad(cwX, cwY));
  EXPECT_TRUE(s.empty());
}

TEST(Selector, QuadsSharingAnEdgeNeverBothClaimAPoint) {
  // Two quads split the square [0,10)² along the slanted edge (3 0)-(7 10). Every point of
  // the square, including points on or next to the shared edge, is in exactly one of them.
  Selector left = quad({0.0, 3.0, 7.0, 0.0}, {0.0, 0.0, 10.0, 10.0});
  Selector right = quad({3.0, 10.0, 10.0, 7.0}, {0.0, 0.0, 10.0, 10.0});
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int onEdgeLeft = 0;
  for (int i = 0; i < 20000; ++i) {
    const double t = unit(gen);
    const double y = 10.0 * t;
    const double x = 3.0 + 4.0 * t; // on the shared edge up to rounding
    const int count = left.contains(x, y, kNoGroup) + right.contains(x, y, kNoGroup);
    ASSERT_EQ(count, 1) << x << " " << y;
    onEdgeLeft += left.contains(x, y, kNoGroup);
    const double px = 10.0 * unit(gen), py = 10.0 * unit(gen);
    ASSERT_EQ(left.contains(px, py, kNoGroup) + right.contains(px, py, kNoGroup), 1);
  }
  // Rounding scatters the sampled points to both sides of the edge; both sides get some.
  EXPECT_GT(onEdgeLeft, 0);
  EXPECT_LT(onEdgeLeft, 20000);
}

TEST(Selector, EllipseOfPalaeohigh) {
  // palaeohigh.py: RANGE ellipse (2000 0) 2000 1000; the boundary is inside (<= 1).
  Selector s;
  ASSERT_FALSE(s.addEllipse(2000.0, 0.0, 2000.0, 1000.0));
  EXPECT_TRUE(s.contains(4000.0, 0.0, kNoGroup));
  EXPECT_TRUE(s.contains(2000.0, 1000.0, kNoGroup));
  EXPECT_FALSE(s.contains(2000.0, 1000.001, kNoGroup));
  EXPECT_TRUE(s.contains(3000.0, 866.0, kNoGroup));  // 0.25 + 0.749956
  EXPECT_FALSE(s.contains(3000.0, 867.0, kNoGroup)); // 0.25 + 0.751689
  EXPECT_EQ(s.str(), "ellipse (2000 0) 2000 1000");
}

TEST(Selector, EllipseWithZeroAxisIsAnError) {
  // The manual's own example `ellipse (2e-2, 0.0) 3e-2, 0.0` has b = 0.
  Selector s;
  auto err = s.addEllipse(2e-2, 0.0, 3e-2, 0.0);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "ellipse semi-axes must be positive and finite (got a = 0.03, b = 0)");
  EXPECT_TRUE(s.addEllipse(0.0, 0.0, -1.0, 1.0));
  EXPECT_TRUE(s.addEllipse(NAN, 0.0, 1.0, 1.0));
}

TEST(Selector, GroupsResolveCaseInsensitively) {
  Selector s;
  ASSERT_FALSE(s.addGroup("Sed"));
  const std::vector<std::string> names{"ball_rand", "sed"};
  ASSERT_FALSE(s.resolveGroups(names));
  EXPECT_TRUE(s.contains(0, 0, 1));
  EXPECT_FALSE(s.contains(0, 0, 0));
  EXPECT_FALSE(s.contains(0, 0, kNoGroup));

  Selector unknown;
  ASSERT_FALSE(unknown.addGroup("struct1"));
  auto err = unknown.resolveGroups(names);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "group 'struct1' is used in RANGE but no particle was ever assigned "
                          "to it (GEN, BALL, GLINE, LOAD or PROP GROUP create groups)");
}

TEST(Selector, AndOrEvaluateLeftToRight) {
  // x [0,1) OR x [5,6) AND y [0,1): left to right means (a OR b) AND c, so (0.5, 3) — in a,
  // not in c — is out; with AND binding tighter it would be in.
  Selector s;
  ASSERT_FALSE(s.addBox(Interval{0.0, 1.0}, std::nullopt));
  ASSERT_FALSE(s.addBox(Interval{5.0, 6.0}, std::nullopt, Join::Or));
  ASSERT_FALSE(s.addBox(std::nullopt, Interval{0.0, 1.0}, Join::And));
  EXPECT_FALSE(s.contains(0.5, 3.0, kNoGroup));
  EXPECT_TRUE(s.contains(0.5, 0.5, kNoGroup));
  EXPECT_TRUE(s.contains(5.5, 0.5, kNoGroup));
  EXPECT_FALSE(s.contains(3.0, 0.5, kNoGroup));
  EXPECT_EQ(s.str(), "x [0, 1) or x [5, 6) and y [0, 1)");
}

TEST(Selector, RectangleAndGroupAsInTheManual) {
  // prop color red range X (1 10) Y (1 10) AND GROUP sed / OR GROUP sed
  const std::vector<std::string> names{"ball_rand", "sed"};
  Selector both, either;
  ASSERT_FALSE(both.addBox(Interval{1, 10}, Interval{1, 10}));
  ASSERT_FALSE(both.addGroup("sed", Join::And));
  ASSERT_FALSE(either.addBox(Interval{1, 10}, Interval{1, 10}));
  ASSERT_FALSE(either.addGroup("sed", Join::Or));
  ASSERT_FALSE(both.resolveGroups(names));
  ASSERT_FALSE(either.resolveGroups(names));
  std::vector<double> x{5, 5, 50, 50}, y{5, 5, 50, 50};
  std::vector<std::int32_t> g{1, 0, 1, 0};
  std::vector<std::size_t> out;
  both.select(x, y, g, out);
  EXPECT_EQ(out, (std::vector<std::size_t>{0}));
  either.select(x, y, g, out);
  EXPECT_EQ(out, (std::vector<std::size_t>{0, 1, 2}));
}

TEST(Selector, BulkSelectIsAscendingAndMatchesContains) {
  Selector s;
  ASSERT_FALSE(s.addEllipse(0.0, 0.0, 3.0, 2.0));
  ASSERT_FALSE(s.addQuad({-1.0, 1.0, 1.0, -1.0}, {-5.0, -5.0, 5.0, 5.0}, Join::Or));
  std::vector<double> x, y;
  std::vector<std::int32_t> g;
  for (int i = 0; i < 1000; ++i) {
    x.push_back(std::sin(i * 1.7) * 4.0);
    y.push_back(std::cos(i * 0.9) * 6.0);
    g.push_back(kNoGroup);
  }
  std::vector<std::size_t> out;
  s.select(x, y, g, out);
  std::size_t k = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (s.contains(x[i], y[i], g[i])) {
      ASSERT_LT(k, out.size());
      EXPECT_EQ(out[k++], i);
    }
  EXPECT_EQ(k, out.size());
  EXPECT_GT(out.size(), 100u);
  EXPECT_LT(out.size(), 900u);
}
