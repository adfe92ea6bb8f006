// Walls (PHYSICS.md §3.2): force only on the left side, end contacts, joints of two walls,
// moving walls, removal of particles that leave BOX.
#include "TestScenes.h"

#include <cmath>

namespace vbox::test {
namespace {

Material disk() { return linear(2500.0, 1e7, 1e7); }

TEST(Wall, PushesOnlyFromItsLeftSide) {
  World w;
  // P1 -> P2 along +x: the left normal is +y.
  ASSERT_EQ(w.createWall(0, -10.0, 0.0, 10.0, 0.0, 1e7, 1e7, 0.0), Status::Ok);
  uint64_t above = addBall(w, -5.0, 0.4, 0.5, disk());
  uint64_t below = addBall(w, 5.0, -0.4, 0.5, disk());
  ASSERT_EQ(w.setTimeStep(1e-5), Status::Ok);
  ASSERT_EQ(w.cycle(1), Status::Ok);
  const ParticleStore &p = w.particles();
  EXPECT_NEAR(p.fy[at(w, above)], 5e6 * 0.1, 1e-3);
  EXPECT_EQ(p.fx[at(w, above)], 0.0);
  EXPECT_EQ(p.fy[at(w, below)], 0.0);
  EXPECT_EQ(p.fx[at(w, below)], 0.0);
}

TEST(Wall, ReversedNodesFlipTheActiveSide) {
  World w;
  ASSERT_EQ(w.createWall(1, 2.0, 40.0, 2.0, 2.0, 1e7, 1e7, 0.0), Status::Ok); // VBOX wall 1
  uint64_t right = addBall(w, 2.4, 20.0, 0.5, disk());
  uint64_t left = addBall(w, 1.6, 10.0, 0.5, disk());
  ASSERT_EQ(w.setTimeStep(1e-5), Status::Ok);
  ASSERT_EQ(w.cycle(1), Status::Ok);
  EXPECT_NEAR(w.particles().fx[at(w, right)], 5e5, 1e-3);
  EXPECT_EQ(w.particles().fx[at(w, left)], 0.0);
}

TEST(Wall, EndContactPushesRadially) {
  World w;
  ASSERT_EQ(w.createWall(0, -10.0, 0.0, 0.0, 0.0, 1e7, 1e7, 0.0), Status::Ok);
  // Beyond P2 = (0, 0), above the line: distance to the node 0.4 along 45 degrees.
  double d = 0.4 / std::sqrt(2.0);
  uint64_t b = addBall(w, d, d, 0.5, disk());
  ASSERT_EQ(w.setTimeStep(1e-5), Status::Ok);
  ASSERT_EQ(w.cycle(1), Status::Ok);
  const ParticleStore &p = w.particles();
  double f = 5e6 * 0.1;
  EXPECT_NEAR(p.fx[at(w, b)], f / std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(p.fy[at(w, b)], f / std::sqrt(2.0), 1e-3);
}

TEST(Wall, JointOfTwoCollinearWallsPushesOnce) {
  for (double x : {0.0, 0.3, -0.3}) {
    World w;
    ASSERT_EQ(w.createWall(0, -10.0, 0.0, 0.0, 0.0, 1e7, 1e7, 0.0), Status::Ok);
    ASSERT_EQ(w.createWall(1, 0.0, 0.0, 10.0, 0.0, 1e7, 1e7, 0.0), Status::Ok);
    uint64_t b = addBall(w, x, 0.4, 0.5, disk());
    ASSERT_EQ(w.setTimeStep(1e-5), Status::Ok);
    ASSERT_EQ(w.cycle(1), Status::Ok) << w.lastError();
    EXPECT_NEAR(w.particles().fy[at(w, b)], 5e5, 1e-3) << "x = " << x;
    EXPECT_NEAR(w.particles().fx[at(w, b)], 0.0, 1e-9);
  }
}

TEST(Wall, ConvexJointPushesOnce) {
  World w;
  // A step corner: floor to (0,0), then a wall down to (0,-10) facing +x.
  ASSERT_EQ(w.createWall(0, -10.0, 0.0, 0.0, 0.0, 1e7, 1e7, 0.0), Status::Ok);
  ASSERT_EQ(w.createWall(1, 0.0, 0.0, 0.0, -10.0, 1e7, 1e7, 0.0), Status::Ok);
  double d = 0.4 / std::sqrt(2.0);
  uint64_t b = addBall(w, d, d, 0.5, disk());
  ASSERT_EQ(w.setTimeStep(1e-5), Status::Ok);
  ASSERT_EQ(w.cycle(1), Status::Ok);
  EXPECT_NEAR(w.particles().fx[at(w, b)], 5e5 / std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(w.particles().fy[at(w, b)], 5e5 / std::sqrt(2.0), 1e-3);
}

TEST(Wall, MovingWallPushesBall) {
  World w;
  ASSERT_EQ(w.createWall(0, 0.0, 10.0, 0.0, -10.0, 1e7, 1e7, 0.0), Status::Ok);
  ASSERT_EQ(w.setWallVelocity(0, 2.0, 0.0), Status::Ok);
  uint64_t b = addBall(w, 1.0, 0.0, 0.5, disk());
  ASSERT_EQ(w.setTimeStep(1e-4), Status::Ok);
  ASSERT_EQ(w.cycle(10000), Status::Ok); // 1 s: wall at x = 2
  EXPECT_GT(w.particles().x[at(w, b)], 2.0);
  EXPECT_GT(w.particles().vx[at(w, b)], 2.0 - 1e-9); // elastic kick at least the wall speed
  EXPECT_GT(w.ledger().wallWork, 0.0);
  EXPECT_EQ(w.wallCrossings(), 0u); // pushed, not passed through
}

TEST(Wall, ParticlesLeavingBoxAreRemovedAndCounted) {
  World w;
  ASSERT_EQ(w.setBox(-10.0, -10.0, 10.0, 10.0), Status::Ok);
  addBall(w, 0.0, 0.0, 0.5, disk());
  uint64_t faller = addBall(w, 5.0, -9.0, 0.5, disk());
  ASSERT_EQ(w.setVelocity(only(w, faller), 2u, 0.0, -10.0, 0.0), Status::Ok);
  ASSERT_EQ(w.setTimeStep(1e-3), Status::Ok);
  ASSERT_EQ(w.cycle(1000), Status::Ok);
  EXPECT_EQ(w.particles().size(), 1u);
  EXPECT_EQ(w.removedCount(), 1u);
  EXPECT_LT(w.particles().indexOfId(faller), 0);
}

} // namespace
} // namespace vbox::test
