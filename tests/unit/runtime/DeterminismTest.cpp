// Determinism (ARCHITECTURE.md §3): a 5,000-particle settling scene gives bit-identical
// particle states for 1 and 2 threads and for any chunk size (the plan never changes results).
#include "TestScenes.h"
#include "contact/ElasticBond.h"

#include <cmath>

namespace vbox::test {
namespace {

// 100 x 50 lattice of disks with deterministic radius jitter, falling into a walled box.
void settlingScene(World &w, const ExecutionPlan &plan) {
  w.setPlan(plan);
  openBox(w, 112.0, 200.0, 1e7, 0.3);
  Material m = linear(2500.0, 1e7, 1e7, 0.3, 0.4);
  addStaggeredRows(w, 100, 50, 1.0, 1.15, m, jitteredRadius);
  ASSERT_EQ(w.setGravity(0.0, -9.8), Status::Ok);
  ASSERT_EQ(w.setTimeStep(1e-3), Status::Ok);
}

TEST(Determinism, OneVersusTwoThreadsBitForBit) {
  ExecutionPlan one, two, small;
  one.threads = 1;
  one.chunkSize = 256;
  two.threads = 2;
  two.chunkSize = 256;
  small.threads = 2;
  small.chunkSize = 100;
  World a, b, c;
  settlingScene(a, one);
  settlingScene(b, two);
  settlingScene(c, small);
  ASSERT_EQ(a.cycle(800), Status::Ok) << a.lastError();
  ASSERT_EQ(b.cycle(800), Status::Ok) << b.lastError();
  ASSERT_EQ(c.cycle(800), Status::Ok) << c.lastError();
  EXPECT_GT(a.neighbours().builds(), 10u);
  EXPECT_EQ(a.particles().size(), 5000u);
  EXPECT_TRUE(sameBits(a.particles().x, b.particles().x));
  EXPECT_TRUE(sameBits(a.particles().y, b.particles().y));
  EXPECT_TRUE(sameBits(a.particles().vx, b.particles().vx));
  EXPECT_TRUE(sameBits(a.particles().vy, b.particles().vy));
  EXPECT_TRUE(sameBits(a.particles().spin, b.particles().spin));
  EXPECT_TRUE(sameBits(a.particles().id, b.particles().id));
  EXPECT_EQ(a.ledger().kinetic, b.ledger().kinetic);
  // Another chunking: the same physics, particle by particle.
  ASSERT_EQ(c.particles().size(), a.particles().size());
  for (std::size_t k = 0; k < a.particles().size(); ++k) {
    std::size_t i = at(c, a.particles().id[k]);
    ASSERT_EQ(a.particles().x[k], c.particles().x[i]) << "particle id " << a.particles().id[k];
    ASSERT_EQ(a.particles().vy[k], c.particles().vy[i]);
  }
}

// The kernel chunks (World::placeChunks): whole gather blocks, an even count, and the two
// halves (a thread's share on two) of equal work to within a block; the work counted is 2 per
// particle and 3 per pair or wall entry of its rows.
TEST(Determinism, KernelChunksAreWholeBlocksOfEvenCountAndEqualHalves) {
  ExecutionPlan plan;
  plan.threads = 1;
  World w;
  settlingScene(w, plan);
  ASSERT_EQ(w.cycle(800), Status::Ok) << w.lastError();
  const std::vector<uint64_t> &c = w.kernelChunks();
  const uint64_t n = w.particles().size();
  ASSERT_EQ(n, 5000u);
  ASSERT_EQ(c.size(), 7u) << "5,000 particles in chunks of 1,024: 5, rounded up to 6";
  EXPECT_EQ(c.front(), 0u);
  EXPECT_EQ(c.back(), n);
  for (std::size_t k = 1; k + 1 < c.size(); ++k) {
    EXPECT_EQ(c[k] % VBOX_GATHER_BLOCK, 0u) << "chunk " << k;
    EXPECT_LT(c[k - 1], c[k]);
  }
  const VerletList &l = w.neighbours();
  auto workBefore = [&](uint64_t i) { return 2 * i + 3 * (uint64_t{l.pairOffset[i]} + l.wallOffset[i]); };
  const uint64_t total = workBefore(n), half = workBefore(c[3]);
  const uint64_t blockWork = workBefore(c[3] + VBOX_GATHER_BLOCK) - half;
  EXPECT_LE(half > total / 2 ? half - total / 2 : total / 2 - half, blockWork);
}

// Continuous radii give every bond parameters of its own (BondTable::paramsByBond, found by
// the bond's index in the kernel): after the Morton re-sorts of a push, bond k's parameters are
// still the springs and limits of its own two radii, and 1 and 2 threads move alike.
void continuousPile(World &w, const ExecutionPlan &plan) {
  w.setPlan(plan);
  openBox(w, 30.0, 40.0, 1e9, 0.3);
  Material m = linear(2500.0, 1e9, 1e9, 0.3, 0.4);
  addStaggeredRows(w, 25, 16, 0.5, 1.02, m, [](int i, int j) {
    double golden = 0.6180339887498949 * (25 * j + i);
    return 0.42 + 0.08 * (golden - std::floor(golden)); // uniform in [0.42, 0.50) m
  });
  ASSERT_EQ(w.setGravity(0.0, -9.8), Status::Ok);
  ASSERT_EQ(w.setTimeStep(2e-4), Status::Ok);
  ASSERT_EQ(w.cycle(8000), Status::Ok) << w.lastError(); // settle, then bond the touching pile
  ASSERT_EQ(w.createElasticBonds(all(w), 1e8, 1e8, 1e6, 1e6, 0.1, 1.0, false, 0.0), Status::Ok);
  ASSERT_EQ(w.setWallVelocity(1, 2.0, 0.0), Status::Ok);
}

TEST(Determinism, ContinuousRadiiBondsKeepTheirOwnParameters) {
  ExecutionPlan one, two;
  one.threads = 1;
  two.threads = 2;
  World a, b;
  continuousPile(a, one);
  continuousPile(b, two);
  ASSERT_EQ(a.cycle(3000), Status::Ok) << a.lastError();
  ASSERT_EQ(b.cycle(3000), Status::Ok) << b.lastError();
  EXPECT_GT(a.neighbours().builds(), 20u); // Morton re-sorts happened
  const BondTable &t = a.bonds();
  ASSERT_GT(t.size(), 500u);
  EXPECT_TRUE(t.paramsByBond);
  const bool slab = a.params().slabBonds();
  for (std::size_t k = 0; k < t.size(); ++k) {
    ASSERT_EQ(t.hot[k].params, k) << "bond " << k;
    BondParams expect{};
    BondCold cold{};
    elasticBondSprings(&expect, &cold, slab, a.particles().radius[t.cold[k].a],
                       a.particles().radius[t.cold[k].b], 1e8, 1e8);
    elasticBondStrengths(&expect, &cold, 1e6, 1e6);
    const BondParams &got = t.paramsOf(k);
    ASSERT_EQ(got.knA, expect.knA) << "bond " << k;
    ASSERT_EQ(got.ksA, expect.ksA) << "bond " << k;
    ASSERT_EQ(got.knI, expect.knI) << "bond " << k;
    ASSERT_EQ(got.fnLimit, expect.fnLimit) << "bond " << k;
    ASSERT_EQ(got.bendArm, expect.bendArm) << "bond " << k;
  }
  EXPECT_EQ(a.intactBondCount(), b.intactBondCount());
  EXPECT_LT(a.intactBondCount(), t.size()) << "the push breaks some bonds";
  EXPECT_TRUE(sameBits(a.particles().x, b.particles().x));
  EXPECT_TRUE(sameBits(a.particles().spin, b.particles().spin));
  EXPECT_EQ(a.ledger().residual(), b.ledger().residual());
}

} // namespace
} // namespace vbox::test
