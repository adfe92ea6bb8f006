// The sliced pair list (runtime/neighbour/PairSlices.h) and the force kernel's sliced pass
// (ContactForceKernel.cpp slicedRows): every pair entry in one slot of its chunk's slices, the
// rows ordered by length, the working copy's load and store; and the sliced pass gives the
// CSR pass's bits (particles, shear history, body B's records, bonds breaking and not) to a
// reader after any number of steps, on 1 and 2 threads.
#include "TestScenes.h"

#include "neighbour/PairSlices.h"

#include <cstring>

namespace vbox::test {
namespace {

// A box of 160 Hertz balls (chunks of 64: three) settled under gravity, bonded by elastic
// bonds weak enough that the push of a wall breaks some of them, with friction and damping.
// Three radii give six bond parameter records, two radii three (then the sliced pass picks
// each bond's law by selects among the records: ContactForceKernel.cpp, FewBondLaws).
void bondedBox(World &w, bool slicePairs, int threads, int radii = 3) {
  ExecutionPlan plan;
  plan.threads = threads;
  plan.chunkSize = 64;
  plan.slicePairs = slicePairs;
  w.setPlan(plan);
  boxOfBalls(w, hertz(2500.0, 1e8, 0.2, 0.3, 0.2), 16, 10, radii);
  ASSERT_EQ(w.setTimeStep(5e-4), Status::Ok);
  ASSERT_EQ(w.cycle(6000), Status::Ok) << w.lastError();
  ASSERT_EQ(w.createElasticBonds(all(w), 1e8, 1e8, 2e6, 2e6, 0.05, 1.0, false, 0.0), Status::Ok)
      << w.lastError();
  ASSERT_EQ(w.setWallVelocity(1, 5.0, 0.0), Status::Ok) << w.lastError();
}

void expectSameState(const World &a, const World &b, const char *what) {
  EXPECT_TRUE(sameBits(a.particles().x, b.particles().x)) << what;
  EXPECT_TRUE(sameBits(a.particles().y, b.particles().y)) << what;
  EXPECT_TRUE(sameBits(a.particles().vx, b.particles().vx)) << what;
  EXPECT_TRUE(sameBits(a.particles().vy, b.particles().vy)) << what;
  EXPECT_TRUE(sameBits(a.particles().spin, b.particles().spin)) << what;
  EXPECT_TRUE(sameBits(a.particles().fx, b.particles().fx)) << what;
  EXPECT_TRUE(sameBits(a.particles().moment, b.particles().moment)) << what;
  const VerletList &la = a.neighbours(), &lb = b.neighbours();
  EXPECT_TRUE(sameBits(la.pairJ, lb.pairJ)) << what;
  EXPECT_TRUE(sameBits(la.pairFs, lb.pairFs)) << what;
  EXPECT_TRUE(sameBits(la.pairB, lb.pairB)) << what;
  EXPECT_TRUE(sameBits(la.wallFs, lb.wallFs)) << what;
  const BondTable &ba = a.bonds(), &bb = b.bonds();
  ASSERT_EQ(ba.size(), bb.size()) << what;
  for (std::size_t k = 0; k < ba.size(); ++k) {
    ASSERT_EQ(ba.hot[k].broken, bb.hot[k].broken) << what << ", bond " << k;
    ASSERT_EQ(std::memcmp(&ba.hot[k].fn, &bb.hot[k].fn, 3 * sizeof(double)), 0)
        << what << ", bond " << k;
  }
  // The ledger's sums run per lane in the sliced pass: their last bits only.
  EXPECT_NEAR(a.ledger().residual(), b.ledger().residual(), 1e-9 * a.ledger().scale()) << what;
  EXPECT_EQ(a.ledger().kinetic, b.ledger().kinetic) << what;
}

TEST(PairSlices, EveryEntryHasOneSlotInItsChunkByRowLength) {
  World w;
  bondedBox(w, true, 1);
  ASSERT_EQ(w.cycle(20), Status::Ok) << w.lastError();
  ASSERT_TRUE(w.ranSlicedPass());
  const VerletList &l = w.neighbours();
  const PairSlices &s = w.pairSlices();
  const std::vector<uint64_t> &chunks = w.kernelChunks();
  ASSERT_GE(chunks.size(), 3u);
  constexpr uint32_t C = PairSlices::kLanes;
  std::vector<uint32_t> seen(l.pairCount(), 0);
  // The granule, gcd(64, VBOX_GATHER_BLOCK), indexes granuleSlice.
  for (std::size_t c = 0; c + 1 < chunks.size(); ++c) {
    const uint32_t first = s.granuleSlice[chunks[c] / 64], last = s.granuleSlice[(chunks[c + 1] + 63) / 64];
    uint32_t rowsWithPairs = 0;
    for (uint64_t i = chunks[c]; i < chunks[c + 1]; ++i)
      rowsWithPairs += l.pairOffset[i + 1] > l.pairOffset[i];
    uint32_t realRows = 0, previousLength = UINT32_MAX;
    for (uint32_t sl = first; sl < last; ++sl) {
      const uint32_t q0 = s.sliceStart[sl], width = (s.sliceStart[sl + 1] - q0) / C;
      ASSERT_EQ((s.sliceStart[sl + 1] - q0) % C, 0u);
      realRows += s.sliceRealRows[sl];
      for (uint32_t lane = 0; lane < C; ++lane) {
        const uint32_t row = s.sliceRows[sl * C + lane], len = s.sliceRowLen[sl * C + lane];
        ASSERT_GE(row, chunks[c]);
        ASSERT_LT(row, chunks[c + 1]);
        if (lane < s.sliceRealRows[sl]) {
          EXPECT_EQ(len, l.pairOffset[row + 1] - l.pairOffset[row]);
          EXPECT_LE(len, previousLength) << "rows by length, longest first";
          EXPECT_GT(len, 0u);
          previousLength = len;
        } else {
          EXPECT_EQ(len, 0u) << "a padded lane";
        }
        if (lane == 0)
          EXPECT_EQ(len, width) << "a slice is as wide as its first row";
        for (uint32_t col = 0; col < width; ++col) {
          const uint32_t q = q0 + col * C + lane;
          if (col < len) {
            const uint32_t k = l.pairOffset[row] + col;
            EXPECT_EQ(s.slotJ[q], l.pairJ[k]);
            EXPECT_EQ(s.pairSlot[k], q);
            ++seen[k];
          } else {
            EXPECT_EQ(s.slotJ[q], row) << "padding names the lane's own row";
          }
        }
      }
    }
    EXPECT_EQ(realRows, rowsWithPairs) << "chunk " << c;
  }
  for (std::size_t k = 0; k < seen.size(); ++k)
    ASSERT_EQ(seen[k], 1u) << "pair entry " << k;
  for (std::size_t e = 0; e < l.inPair.size(); ++e)
    ASSERT_EQ(s.inSlot[e], s.pairSlot[l.inPair[e]]);
  for (std::size_t e = 0; e < l.inPairByCount.size(); ++e)
    ASSERT_EQ(s.inSlotByCount[e], s.pairSlot[l.inPairByCount[e]]);
}

TEST(PairSlices, LoadThenStoreKeepsThePairState) {
  World w;
  bondedBox(w, true, 1);
  ASSERT_EQ(w.cycle(200), Status::Ok) << w.lastError();
  VerletList l = w.neighbours();
  BondTable bonds = w.bonds();
  PairSlices s;
  s.build(l, w.kernelChunks(), 64);
  s.load(l, bonds);
  for (std::size_t k = 0; k < l.pairCount(); ++k) {
    const uint32_t q = s.pairSlot[k];
    ASSERT_EQ(s.slotFs[q], l.pairFs[k]);
    const int32_t b = l.pairBond[k];
    const bool intact = b >= 0 && !bonds.hot[b].broken;
    ASSERT_EQ(s.slotBondIntact[q], intact ? 1u : 0u);
    ASSERT_EQ(s.slotBondFn[q], intact ? bonds.hot[b].fn : 0.0);
  }
  VerletList stored = l;
  BondTable storedBonds = bonds;
  s.store(stored, storedBonds);
  EXPECT_TRUE(sameBits(stored.pairFs, l.pairFs));
  EXPECT_TRUE(sameBits(stored.pairB, l.pairB));
  for (std::size_t k = 0; k < bonds.size(); ++k)
    ASSERT_EQ(std::memcmp(&storedBonds.hot[k], &bonds.hot[k], sizeof(BondState)), 0);
}

// The sliced pass against the CSR pass: the same bits after the settling (no bonds: the CSR
// pass for both), after 150 push steps (a reader mid-run: bonds() and neighbours() store the
// kernels' working copy) and after 1,500 more, with bonds breaking; on 1 and 2 threads, with
// six parameter records (the laws loaded by index) and with three (picked by selects).
TEST(PairSlices, SlicedPassGivesTheCsrPassBits) {
  for (int radii : {3, 2}) {
    for (int threads : {1, 2}) {
      World sliced, csr;
      bondedBox(sliced, true, threads, radii);
      bondedBox(csr, false, threads, radii);
      EXPECT_EQ(sliced.bonds().params.size(), radii == 3 ? 6u : 3u);
      const uint64_t bonds = sliced.bonds().size();
      ASSERT_GT(bonds, 200u);
      ASSERT_EQ(sliced.cycle(150), Status::Ok) << sliced.lastError();
      ASSERT_EQ(csr.cycle(150), Status::Ok) << csr.lastError();
      EXPECT_TRUE(sliced.ranSlicedPass());
      EXPECT_FALSE(csr.ranSlicedPass());
      expectSameState(sliced, csr,
                      threads == 1 ? "150 steps, 1 thread" : "150 steps, 2 threads");
      ASSERT_EQ(sliced.cycle(1500), Status::Ok) << sliced.lastError();
      ASSERT_EQ(csr.cycle(1500), Status::Ok) << csr.lastError();
      expectSameState(sliced, csr,
                      threads == 1 ? "1,650 steps, 1 thread" : "1,650 steps, 2 threads");
      const uint64_t broken = sliced.brokenBondCount();
      EXPECT_GT(broken, 0u) << "the push breaks bonds";
      EXPECT_LT(broken, bonds) << "and keeps some";
    }
  }
}

// An edit between runs (BOND's breakage by range) reaches the working copy, and a scene the
// sliced pass does not cover (a linear material) keeps the CSR pass.
TEST(PairSlices, EditsBetweenRunsAndUncoveredScenes) {
  World sliced, csr;
  bondedBox(sliced, true, 1);
  bondedBox(csr, false, 1);
  ASSERT_EQ(sliced.cycle(100), Status::Ok);
  ASSERT_EQ(csr.cycle(100), Status::Ok);
  Selection left;
  for (uint32_t i = 0; i < sliced.particles().size(); ++i)
    if (sliced.particles().x[i] < 6.0)
      left.push_back(i);
  ASSERT_EQ(sliced.breakBonds(left), Status::Ok);
  ASSERT_EQ(csr.breakBonds(left), Status::Ok);
  ASSERT_EQ(sliced.cycle(300), Status::Ok);
  ASSERT_EQ(csr.cycle(300), Status::Ok);
  EXPECT_TRUE(sliced.ranSlicedPass());
  expectSameState(sliced, csr, "after BOND breakage by range");

  World linearBox;
  ExecutionPlan plan;
  plan.threads = 1;
  linearBox.setPlan(plan);
  boxOfBalls(linearBox, linear(2500.0, 1e7, 1e7, 0.3, 0.2), 8, 6);
  ASSERT_EQ(linearBox.setTimeStep(2e-4), Status::Ok);
  ASSERT_EQ(linearBox.cycle(500), Status::Ok);
  ASSERT_EQ(linearBox.createElasticBonds(all(linearBox), 1e8, 1e8, 1e6, 1e6, 0.05, 1.0, false, 0.0),
            Status::Ok);
  ASSERT_EQ(linearBox.cycle(10), Status::Ok);
  EXPECT_FALSE(linearBox.ranSlicedPass()) << "the sliced pass covers uniform Hertz only";
}

} // namespace
} // namespace vbox::test
