// BondTable: the hot and cold bond arrays stay one bond per index through sorting, look-up and
// particle re-indexing, and keep their parameters while sharing equal ones (docs/performance.md
// "Bond hot/cold split", "Bond parameters shared").
#include "engine/BondTable.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vbox {
namespace {

// Bond (a, b) with a moment and a cold field that identify it after the arrays move.
void addBond(BondTable &t, uint32_t a, uint32_t b, double m) {
  t.append(a, b, VBOX_BOND_ELASTIC);
  t.hot.back().m = m;
  t.cold.back().rbar = 10.0 * m;
}

TEST(BondTable, SortKeepsEachBondsRecordsTogether) {
  BondTable t;
  addBond(t, 3, 4, 1.0);
  addBond(t, 0, 5, 2.0);
  addBond(t, 1, 2, 3.0);
  addBond(t, 0, 2, 4.0);
  addBond(t, 2, 3, 5.0);
  t.sortByEnds();
  const uint32_t a[] = {0, 0, 1, 2, 3}, b[] = {2, 5, 2, 3, 4};
  const double m[] = {4.0, 2.0, 3.0, 5.0, 1.0};
  ASSERT_EQ(t.size(), 5u);
  ASSERT_EQ(t.cold.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(t.cold[k].a, a[k]);
    EXPECT_EQ(t.cold[k].b, b[k]);
    EXPECT_EQ(t.hot[k].m, m[k]);
    EXPECT_EQ(t.cold[k].rbar, 10.0 * m[k]);
  }
  EXPECT_TRUE(t.consistentFor(6));
  EXPECT_FALSE(t.consistentFor(5)) << "b = 5 needs 6 particles";
  EXPECT_EQ(t.find(1, 2), 2);
  EXPECT_EQ(t.find(3, 4), 4);
  EXPECT_EQ(t.find(2, 1), -1);
  EXPECT_EQ(t.find(0, 3), -1);
}

TEST(BondTable, RemapDropsDeletedParticlesAndTurnsTheMoment) {
  BondTable t;
  addBond(t, 0, 1, 1.0);
  addBond(t, 0, 2, 2.0);
  addBond(t, 1, 3, 3.0);
  addBond(t, 2, 3, 4.0);
  t.hot[3].broken = 1;
  // Particle 1 deleted; 0 -> 2, 2 -> 0, 3 -> 1.
  t.remap({2, -1, 0, 1});
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.cold[0].a, 0u); // was (2, 3): ends kept in order
  EXPECT_EQ(t.cold[0].b, 1u);
  EXPECT_EQ(t.hot[0].m, 4.0);
  EXPECT_EQ(t.hot[0].broken, 1u);
  EXPECT_EQ(t.cold[1].a, 0u); // was (0, 2): ends swapped, so the moment changes sign
  EXPECT_EQ(t.cold[1].b, 2u);
  EXPECT_EQ(t.hot[1].m, -2.0);
  EXPECT_EQ(t.cold[1].rbar, 20.0);
  EXPECT_EQ(t.intactCount(), 1u);
  EXPECT_TRUE(t.consistentFor(3));
}

TEST(BondTable, ResetKeepsTheEndsOnly) {
  BondTable t;
  addBond(t, 1, 4, 3.0);
  t.ownParams(0).fnc = 7.0;
  t.hot[0].broken = 1;
  BondParams &law = t.reset(0, VBOX_BOND_CONTACT);
  EXPECT_EQ(&law, &t.params[t.hot[0].params]);
  EXPECT_EQ(t.kind(0), static_cast<uint32_t>(VBOX_BOND_CONTACT));
  EXPECT_EQ(t.hot[0].broken, 0u);
  EXPECT_EQ(t.paramsOf(0).fnc, 0.0);
  EXPECT_EQ(t.hot[0].m, 0.0);
  EXPECT_EQ(t.cold[0].a, 1u);
  EXPECT_EQ(t.cold[0].b, 4u);
  EXPECT_EQ(t.cold[0].rbar, 0.0);
}

// Bonds (a, a + 1) for a = n - 1 down to 0, knA = 1 + a % 3: three distinct parameter sets.
BondTable chainOfThreeSets(uint32_t n) {
  BondTable t;
  for (uint32_t a = n; a-- > 0;) {
    addBond(t, a, a + 1, 1.0 + a);
    t.params[t.hot.back().params].knA = 1.0 + a % 3;
  }
  return t;
}

TEST(BondTable, EqualParametersAreSharedInTheOrderOfFirstUse) {
  BondTable t = chainOfThreeSets(16);
  t.sortByEnds();
  EXPECT_FALSE(t.paramsByBond);
  ASSERT_EQ(t.params.size(), 3u);
  for (std::size_t k = 0; k < 16; ++k) {
    EXPECT_EQ(t.cold[k].a, k);
    EXPECT_EQ(t.hot[k].m, 1.0 + k);
    EXPECT_EQ(t.hot[k].params, k % 3);
    EXPECT_EQ(t.paramsOf(k).knA, 1.0 + k % 3);
    EXPECT_EQ(t.kind(k), static_cast<uint32_t>(VBOX_BOND_ELASTIC));
  }
  // Changing one bond's parameters leaves the bonds that shared them as they were.
  t.ownParams(0).knA = 9.0;
  EXPECT_EQ(t.paramsOf(3).knA, 1.0);
  t.shareParams();
  ASSERT_EQ(t.params.size(), 4u);
  EXPECT_EQ(t.paramsOf(0).knA, 9.0);
  EXPECT_EQ(t.hot[3].params, 3u) << "knA 1 is now used first by bond 3";
  EXPECT_EQ(t.hot[6].params, 3u);
  EXPECT_TRUE(t.consistentFor(17));
}

TEST(BondTable, AppendedBondsShareWhatIsBitIdentical) {
  BondTable t = chainOfThreeSets(16), more;
  addBond(more, 20, 21, 20.0);
  more.params[more.hot[0].params].knA = 3.0;
  addBond(more, 20, 22, 21.0);
  more.params[more.hot[1].params].knA = -0.0; // not 0.0: the kernels would compute other bits
  t.append(more);
  t.sortByEnds();
  ASSERT_EQ(t.size(), 18u);
  ASSERT_EQ(t.params.size(), 4u);
  EXPECT_EQ(t.hot[16].params, t.hot[2].params) << "(20, 21) and (2, 3) have knA 3";
  EXPECT_EQ(t.hot[17].params, 3u);
  EXPECT_TRUE(std::signbit(t.paramsOf(17).knA));
  EXPECT_EQ(t.hot[17].m, 21.0);
  EXPECT_TRUE(t.consistentFor(23));
}

TEST(BondTable, ParametersThatHardlyRepeatStayOnePerBond) {
  BondTable t = chainOfThreeSets(4); // 3 sets for 4 bonds: sharing would save 1 record
  t.sortByEnds();
  EXPECT_TRUE(t.paramsByBond);
  ASSERT_EQ(t.params.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(t.hot[k].params, k);
    EXPECT_EQ(t.paramsOf(k).knA, 1.0 + k % 3);
  }
  EXPECT_TRUE(t.consistentFor(5));
  t.ownParams(1).knA = 5.0;
  EXPECT_FALSE(t.paramsByBond) << "bond 1's record is no longer the second";
  EXPECT_EQ(t.paramsOf(1).knA, 5.0);
  EXPECT_TRUE(t.consistentFor(5));
}

TEST(BondTable, UnequalArraysAreInconsistent) {
  BondTable t;
  addBond(t, 0, 1, 1.0);
  t.cold.push_back(BondCold{1, 2, 0.0, 0.0, 0.0, 0.0, 0.0});
  EXPECT_FALSE(t.consistentFor(3));
}

} // namespace
} // namespace vbox
