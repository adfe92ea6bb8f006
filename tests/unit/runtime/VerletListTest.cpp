// VerletList: pairs within the skin, bonded pairs at any distance, the incoming transpose, and
// shear history that follows its pair through rebuilds and particle reordering.
#include "engine/BondTable.h"
#include "neighbour/VerletList.h"
#include "particles/ParticleStore.h"
#include "particles/Walls.h"

#include <gtest/gtest.h>

namespace vbox {
namespace {

double historyOf(const VerletList &l, uint32_t i, uint32_t j) {
  for (uint32_t k = l.pairOffset[i]; k < l.pairOffset[i + 1]; ++k)
    if (l.pairJ[k] == j)
      return l.pairFs[k];
  return -1.0;
}

TEST(VerletList, PairsBondsAndTranspose) {
  ParticleStore p;
  Material m;
  m.density = 1.0;
  p.add(0.0, 0.0, 0.5, m, -1, true);  // 0
  p.add(1.05, 0.0, 0.5, m, -1, true); // 1: within the skin of 0
  p.add(5.0, 0.0, 0.5, m, -1, true);  // 2: far, but bonded to 0
  p.add(2.1, 0.0, 0.5, m, -1, true);  // 3: within the skin of 1
  Walls walls;
  BondTable bonds;
  bonds.append(0, 2);
  bonds.hot[0].kind = VBOX_BOND_ELASTIC;
  VerletList l;
  l.build(p, walls, bonds, 0.1, 2, 2);
  ASSERT_EQ(l.pairCount(), 3u);
  EXPECT_EQ(l.pairJ[0], 1u);
  EXPECT_EQ(l.pairJ[1], 2u);
  EXPECT_EQ(l.pairBond[1], 0);
  EXPECT_EQ(l.pairBond[0], -1);
  EXPECT_EQ(l.pairJ[2], 3u); // row 1
  EXPECT_EQ(l.inOffset[4] - l.inOffset[3], 1u);
  EXPECT_EQ(l.inPair[l.inOffset[3]], 2u);
}

TEST(VerletList, HistorySurvivesRebuildAndReorder) {
  ParticleStore p;
  Material m;
  m.density = 1.0;
  for (int k = 0; k < 4; ++k)
    p.add(0.95 * k, 0.0, 0.5, m, -1, true);
  Walls walls;
  ASSERT_TRUE(walls.create(0, -10.0, -0.45, 10.0, -0.45, 1.0, 1.0, 0.0));
  VerletList l;
  l.build(p, walls, {}, 0.1, 2, 1);
  ASSERT_EQ(l.pairCount(), 3u);
  for (uint32_t k = 0; k < 3; ++k)
    l.pairFs[k] = 10.0 + k; // (0,1) 10, (1,2) 11, (2,3) 12
  ASSERT_EQ(l.wallOffset[4], 4u);
  l.wallFs[2] = 42.0; // particle 2 on the floor
  l.build(p, walls, {}, 0.1, 2, 1);
  EXPECT_EQ(historyOf(l, 1, 2), 11.0);
  // Reverse the particles: old i -> 3 - i.
  std::vector<uint32_t> order = {3, 2, 1, 0};
  std::vector<int64_t> oldToNew = {3, 2, 1, 0};
  p.reorder(order);
  l.remap(oldToNew, 4);
  l.build(p, walls, {}, 0.1, 2, 2);
  EXPECT_EQ(historyOf(l, 2, 3), 10.0);
  EXPECT_EQ(historyOf(l, 1, 2), 11.0);
  EXPECT_EQ(historyOf(l, 0, 1), 12.0);
  EXPECT_EQ(l.wallFs[l.wallOffset[1]], 42.0);
}

} // namespace
} // namespace vbox
