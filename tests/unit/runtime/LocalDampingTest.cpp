// V13 local damping (PHYSICS.md §6, §12): first maximum overlap of a disk released on a wall.
#include "TestScenes.h"

#include "contact/LocalDamping.h"

#include <cmath>

namespace vbox::test {
namespace {

TEST(LocalDamping, ForceSign) {
  EXPECT_EQ(localDampingForce(0.4, -10.0, 2.0), -4.0);
  EXPECT_EQ(localDampingForce(0.4, -10.0, -2.0), 4.0);
  EXPECT_EQ(localDampingForce(0.4, 10.0, 0.0), 0.0);
}

// The signed zeros of alpha |F| * -sign(v): -0 against a positive velocity, +0 against a
// negative one, +0 at rest (either zero), as the product gives them.
TEST(LocalDamping, SignedZeros) {
  EXPECT_TRUE(std::signbit(localDampingForce(0.4, 0.0, 2.0)));
  EXPECT_TRUE(std::signbit(localDampingForce(0.0, 10.0, 2.0)));
  EXPECT_FALSE(std::signbit(localDampingForce(0.4, 0.0, -2.0)));
  EXPECT_FALSE(std::signbit(localDampingForce(0.4, 10.0, -0.0)));
  EXPECT_EQ(localDampingForce(0.4, -10.0, -0.0), 0.0);
}

double firstMaxOverlap(double alpha) {
  World w;
  EXPECT_EQ(w.createWall(0, -10.0, 0.0, 10.0, 0.0, 1e7, 1e7, 0.0), Status::Ok);
  uint64_t b = addBall(w, 0.0, 0.5, 0.5, linear(2500.0, 1e7, 1e7, 0.0, alpha));
  EXPECT_EQ(w.setGravity(0.0, -9.8), Status::Ok);
  EXPECT_EQ(w.setTimeStep(1e-5), Status::Ok);
  double best = 0.0;
  for (int k = 0; k < 100000; ++k) {
    EXPECT_EQ(w.cycle(1), Status::Ok);
    double overlap = 0.5 - w.particles().y[at(w, b)];
    if (overlap < best)
      break;
    best = overlap;
  }
  return best;
}

TEST(LocalDamping, FirstMaximumOverlapV13) {
  EXPECT_NEAR(firstMaxOverlap(0.0), 7.696902e-3, 7.696902e-3 * 1e-6);
  EXPECT_NEAR(firstMaxOverlap(0.4), 6.367854e-3, 6.367854e-3 * 1e-6);
  EXPECT_NEAR(firstMaxOverlap(0.7), 5.465124e-3, 5.465124e-3 * 1e-6);
}

} // namespace
} // namespace vbox::test
