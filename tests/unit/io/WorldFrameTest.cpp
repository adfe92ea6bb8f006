// Tests of runtime/io/WorldFrame: the engine's state as the writers see it, bond force signs.
#include "io/WorldFrame.h"

#include <gtest/gtest.h>

using namespace vbox;

namespace {

Material stiff() {
  Material m;
  m.density = 2500;
  m.kn = 1e8;
  m.ks = 1e8;
  m.model = VBOX_MODEL_LINEAR;
  return m;
}

/// Two touching balls of radius 1 bonded by a contact bond, the right one moving at vx.
World bondedPair(double vx) {
  World w;
  w.setDefaultMaterial(stiff());
  uint64_t id = 0;
  EXPECT_EQ(w.addParticle(0, 0, 1, -1, &id), Status::Ok);
  EXPECT_EQ(w.addParticle(2, 0, 1, w.particles().groupIndex("top"), &id), Status::Ok);
  EXPECT_EQ(w.createContactBonds({0, 1}, 1e12, 1e12, 1e-6, 1.0), Status::Ok) << w.lastError();
  EXPECT_EQ(w.createWall(3, 0, -1, 10, -1, 1e8, 1e8, 0), Status::Ok);
  EXPECT_EQ(w.setTimeStep(1e-5), Status::Ok);
  EXPECT_EQ(w.setVelocity({1}, 1u, vx, 0, 0), Status::Ok) << w.lastError();
  return w;
}

} // namespace

TEST(WorldFrame, SpansTheStoreAndConvertsWallsAndBonds) {
  World w = bondedPair(0);
  const std::pair<std::int32_t, int> colours[] = {{3, 7}};
  io::WorldFrame view(w, colours);
  const io::Frame &f = view.frame();
  ASSERT_EQ(f.particles.size(), 2u);
  EXPECT_EQ(f.particles.x.data(), w.particles().x.data()) << "a view, not a copy";
  EXPECT_EQ(f.particles.radius[1], 1.0);
  EXPECT_EQ(f.particles.group[0], -1);
  EXPECT_EQ(f.groupNames[static_cast<size_t>(f.particles.group[1])], "top");
  ASSERT_EQ(f.walls.size(), 1u);
  EXPECT_EQ(f.walls[0].id, 3);
  EXPECT_EQ(f.walls[0].x2, 10.0);
  EXPECT_EQ(f.walls[0].colour, 7);
  ASSERT_EQ(f.bonds.size(), 1u);
  EXPECT_TRUE(f.bonds[0].intact);
  EXPECT_EQ(f.bonds[0].normalForce, 0.0) << "no step yet: no force";
}

TEST(WorldFrame, BondForceIsPositiveInTensionNegativeInCompression) {
  World apart = bondedPair(+1.0);
  ASSERT_EQ(apart.cycle(20), Status::Ok) << apart.lastError();
  EXPECT_GT(io::WorldFrame(apart).frame().bonds[0].normalForce, 0.0);
  World together = bondedPair(-1.0);
  ASSERT_EQ(together.cycle(20), Status::Ok) << together.lastError();
  EXPECT_LT(io::WorldFrame(together).frame().bonds[0].normalForce, 0.0);
  EXPECT_EQ(io::WorldFrame(together).frame().step, 20u);
}
