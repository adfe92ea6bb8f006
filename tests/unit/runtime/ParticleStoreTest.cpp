// ParticleStore: stable ids through reordering and deletion, group table, mass from SET DISK.
#include "particles/ParticleStore.h"

#include <gtest/gtest.h>

namespace vbox {
namespace {

TEST(ParticleStore, IdsSurviveReorderAndDeletion) {
  ParticleStore p;
  Material m;
  m.density = 1000.0;
  int32_t g = p.groupIndex("layer1");
  for (int k = 0; k < 5; ++k)
    p.add(k, 0.0, 0.5 + 0.1 * k, m, g, true);
  EXPECT_EQ(p.groupIndex("layer1"), g);
  EXPECT_EQ(p.findGroup("nope"), -1);
  p.vx[3] = 7.0;
  p.reorder({4, 3, 1}); // drops 0 and 2
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p.id[0], 4u);
  EXPECT_EQ(p.id[1], 3u);
  EXPECT_EQ(p.vx[1], 7.0);
  EXPECT_DOUBLE_EQ(p.radius[2], 0.6);
  EXPECT_EQ(p.indexOfId(1), 2);
  EXPECT_EQ(p.indexOfId(0), -1);
  EXPECT_EQ(p.nextId(), 5u);
  EXPECT_EQ(p.groupNames()[p.group[0]], "layer1");
}

TEST(ParticleStore, DiskAndSphereMass) {
  ParticleStore p;
  Material m;
  m.density = 2500.0;
  p.add(0.0, 0.0, 0.5, m, -1, true);
  EXPECT_NEAR(p.mass[0], 1963.495408, 1e-6);
  EXPECT_NEAR(p.inertia[0], 0.5 * 1963.495408 * 0.25, 1e-6);
  p.updateMassAll(false);
  EXPECT_NEAR(p.inertia[0], 0.4 * p.mass[0] * 0.25, 1e-9);
}

} // namespace
} // namespace vbox
