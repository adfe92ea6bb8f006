// Tests of runtime/generate/GLine: the manual's GLINE examples, the end rule, validation.
#include "generate/GLine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace vbox;

namespace {

GLineRequest manualRow(double cratio) {
  // GLINE RAD=0.5 P1 (2.0 10.0) P2 (40.0 10.0) ... [CRATIO=0.8]
  GLineRequest req;
  req.x1 = 2.0;
  req.y1 = 10.0;
  req.x2 = 40.0;
  req.y2 = 10.0;
  req.radius = 0.5;
  req.cratio = cratio;
  return req;
}

} // namespace

TEST(GLine, TouchingRowEndsExactlyOnP2) {
  std::vector<double> x, y;
  const GLineRequest req = manualRow(1.0);
  ASSERT_FALSE(validateGLine(req));
  placeRow(req, x, y);
  ASSERT_EQ(x.size(), 39u);
  for (std::size_t k = 0; k < x.size(); ++k) {
    EXPECT_EQ(x[k], 2.0 + static_cast<double>(k));
    EXPECT_EQ(y[k], 10.0);
  }
}

TEST(GLine, CratioShortensTheSpacingAndTheRowStopsBeforeP2) {
  // |OA| = (rO + rA)·cratio = (0.5 + 0.5)·0.8 = 0.8; 38 / 0.8 = 47.5 spacings fit.
  std::vector<double> x, y;
  placeRow(manualRow(0.8), x, y);
  ASSERT_EQ(x.size(), 48u);
  EXPECT_EQ(x.front(), 2.0);
  EXPECT_NEAR(x.back(), 39.6, 1e-12);
  for (std::size_t k = 1; k < x.size(); ++k)
    EXPECT_NEAR(x[k] - x[k - 1], 0.8, 1e-12);
}

TEST(GLine, ExtensRigidBaseRows) {
  // extens_rigid.py: GLINE P1 (10000 1000) P2 (40000 1000) RAD 80: 30000 / 160 = 187.5.
  GLineRequest req;
  req.x1 = 10000.0;
  req.y1 = 1000.0;
  req.x2 = 40000.0;
  req.y2 = 1000.0;
  req.radius = 80.0;
  std::vector<double> x, y;
  placeRow(req, x, y);
  ASSERT_EQ(x.size(), 188u);
  EXPECT_EQ(x.back(), 10000.0 + 187 * 160.0);
  // ... and P1 (10000 1160) P2 (20000 1160): 62.5 spacings, 63 particles.
  req.y1 = req.y2 = 1160.0;
  req.x2 = 20000.0;
  x.clear();
  y.clear();
  placeRow(req, x, y);
  EXPECT_EQ(x.size(), 63u);
}

TEST(GLine, SlantedRowKeepsSpacingAndSnapsOntoP2) {
  GLineRequest req;
  req.x1 = 0.0;
  req.y1 = 0.0;
  req.x2 = 30.0;
  req.y2 = 40.0; // length 50
  req.radius = 2.5;
  std::vector<double> x, y;
  placeRow(req, x, y);
  ASSERT_EQ(x.size(), 11u);
  EXPECT_EQ(x.back(), 30.0);
  EXPECT_EQ(y.back(), 40.0);
  for (std::size_t k = 1; k < x.size(); ++k)
    EXPECT_NEAR(std::hypot(x[k] - x[k - 1], y[k] - y[k - 1]), 5.0, 1e-12);
}

TEST(GLine, DegenerateAndShortRows) {
  GLineRequest point = manualRow(1.0);
  point.x2 = point.x1;
  point.y2 = point.y1;
  std::vector<double> x, y;
  placeRow(point, x, y);
  EXPECT_EQ(x.size(), 1u);
  GLineRequest shortRow = manualRow(1.0);
  shortRow.x2 = 2.5; // shorter than one spacing
  x.clear();
  y.clear();
  placeRow(shortRow, x, y);
  ASSERT_EQ(x.size(), 1u);
  EXPECT_EQ(x[0], 2.0);
}

TEST(GLine, ValidationErrors) {
  GLineRequest req = manualRow(0.0);
  EXPECT_EQ(validateGLine(req)->message,
            "GLINE CRATIO 0 is outside (0, 1]: it is the centre distance over the sum of radii, "
            "1 for touching particles");
  req.cratio = 1.2;
  EXPECT_TRUE(validateGLine(req));
  req = manualRow(1.0);
  req.radius = -0.5;
  EXPECT_EQ(validateGLine(req)->message, "GLINE RAD -0.5 must be a positive finite number");
  req = manualRow(1.0);
  req.x2 = NAN;
  EXPECT_EQ(validateGLine(req)->message, "GLINE P1 and P2 must be finite points");
  req = manualRow(1e-9);
  EXPECT_NE(validateGLine(req)->message.find("GLINE would make"), std::string::npos);
}
