// World::restore (RES): a state copied out of a running world and restored into a fresh one
// continues bit for bit; an inconsistent state is refused.
#include "TestScenes.h"

#include <cstring>

namespace vbox::test {
namespace {

// A bonded, walled pile of 400 disks (linear unless given, bonded after settleSteps), pushed
// by a moving wall.
void pushedPile(World &w, const Material &m = linear(2500.0, 1e9, 1e9, 0.3, 0.4),
                uint64_t settleSteps = 0) {
  openBox(w, 30.0, 40.0, 1e9, 0.3);
  addStaggeredRows(w, 25, 16, 0.5, 1.02, m,
                   [](int i, int j) { return 0.45 + 0.05 * ((i + j) % 2); });
  ASSERT_EQ(w.setGravity(0.0, -9.8), Status::Ok);
  ASSERT_EQ(w.setTimeStep(2e-4), Status::Ok);
  ASSERT_EQ(w.cycle(settleSteps), Status::Ok) << w.lastError();
  ASSERT_EQ(w.createElasticBonds(all(w), 1e8, 1e8, 1e6, 1e6, 0.05, 1.0, false, 0.0), Status::Ok);
  ASSERT_EQ(w.setWallVelocity(1, 2.0, 0.0), Status::Ok);
}

WorldState stateOf(const World &w) {
  WorldState s;
  s.particles = w.particles();
  s.walls = w.walls();
  s.bonds = w.bonds();
  const VerletList &l = w.neighbours();
  s.lists.pairOffset = l.pairOffset;
  s.lists.pairJ = l.pairJ;
  s.lists.pairFs = l.pairFs;
  s.lists.pairBond = l.pairBond;
  s.lists.wallOffset = l.wallOffset;
  s.lists.wallIndex = l.wallIndex;
  s.lists.wallFs = l.wallFs;
  s.lists.x0 = l.x0;
  s.lists.y0 = l.y0;
  s.listBuilds = l.builds();
  s.params = w.params();
  s.hasBox = w.hasBox();
  std::copy(w.box(), w.box() + 4, s.box);
  s.step = w.step();
  s.time = w.time();
  s.removed = w.removedCount();
  s.ledger = w.ledger();
  return s;
}

// The same bonds intact and the same x, vy and spin, bit for bit.
void expectSameMotion(World &a, World &b) {
  EXPECT_EQ(a.intactBondCount(), b.intactBondCount());
  const ParticleStore &pa = a.particles(), &pb = b.particles();
  ASSERT_EQ(pa.size(), pb.size());
  EXPECT_EQ(std::memcmp(pa.x.data(), pb.x.data(), pa.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(pa.vy.data(), pb.vy.data(), pa.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(pa.spin.data(), pb.spin.data(), pa.size() * sizeof(double)), 0);
}

TEST(Restore, ResumedRunIsBitIdentical) {
  World a;
  pushedPile(a);
  ASSERT_EQ(a.cycle(1500), Status::Ok) << a.lastError();
  World b;
  ASSERT_EQ(b.restore(stateOf(a)), Status::Ok) << b.lastError();
  ASSERT_EQ(a.cycle(1500), Status::Ok) << a.lastError();
  ASSERT_EQ(b.cycle(1500), Status::Ok) << b.lastError();
  EXPECT_GT(a.neighbours().builds(), 20u); // re-sorts happened on both sides
  EXPECT_EQ(a.step(), b.step());
  expectSameMotion(a, b);
  EXPECT_EQ(a.particles().id, b.particles().id);
  EXPECT_EQ(a.ledger().residual(), b.ledger().residual());
}

// Chunks placed by work (World::placeChunks) come from the restored lists: the same chunks,
// so the same ledger bits, on 2 threads before and 1 thread after the restore.
TEST(Restore, RestoredListsGiveTheSameKernelChunksAndLedgerBits) {
  ExecutionPlan two;
  two.threads = 2;
  two.chunkSize = 100; // chunks start at multiples of 4 (and cut the gather's blocks)
  World a;
  a.setPlan(two);
  pushedPile(a);
  ASSERT_EQ(a.cycle(1500), Status::Ok) << a.lastError();
  ASSERT_FALSE(a.listsDirty());
  ExecutionPlan one = two;
  one.threads = 1;
  World b;
  b.setPlan(one);
  ASSERT_EQ(b.restore(stateOf(a)), Status::Ok) << b.lastError();
  EXPECT_EQ(b.kernelChunks(), a.kernelChunks());
  EXPECT_EQ(a.kernelChunks().size(), 5u) << "400 particles in chunks of 100";
  ASSERT_EQ(a.cycle(1500), Status::Ok) << a.lastError();
  ASSERT_EQ(b.cycle(1500), Status::Ok) << b.lastError();
  EXPECT_EQ(b.kernelChunks(), a.kernelChunks());
  const ParticleStore &pa = a.particles(), &pb = b.particles();
  ASSERT_EQ(pa.size(), pb.size());
  EXPECT_EQ(std::memcmp(pa.x.data(), pb.x.data(), pa.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(pa.vy.data(), pb.vy.data(), pa.size() * sizeof(double)), 0);
  EXPECT_EQ(a.ledger().kinetic, b.ledger().kinetic);
  EXPECT_EQ(a.ledger().bondStrain, b.ledger().bondStrain);
  EXPECT_EQ(a.ledger().damping, b.ledger().damping);
  EXPECT_EQ(a.ledger().residual(), b.ledger().residual());
}

// A uniform Hertz pile runs the sliced pass (World::slicedPassCovers), whose working copy
// the state is read through (World::syncPairState) and rebuilt from after the restore: the
// resumed run is bit-identical, ledger included (both sides sum per lane).
TEST(Restore, SlicedPassResumesBitIdentical) {
  World a;
  pushedPile(a, hertz(2500.0, 1e8, 0.2, 0.3, 0.4), 6000);
  ASSERT_EQ(a.cycle(700), Status::Ok) << a.lastError();
  ASSERT_TRUE(a.ranSlicedPass());
  World b;
  ASSERT_EQ(b.restore(stateOf(a)), Status::Ok) << b.lastError();
  ASSERT_EQ(a.cycle(900), Status::Ok) << a.lastError();
  ASSERT_EQ(b.cycle(900), Status::Ok) << b.lastError();
  EXPECT_TRUE(b.ranSlicedPass());
  EXPECT_GT(a.intactBondCount(), 0u);
  expectSameMotion(a, b);
  const BondTable &ba = a.bonds(), &bb = b.bonds();
  ASSERT_EQ(ba.size(), bb.size());
  EXPECT_EQ(std::memcmp(ba.hot.data(), bb.hot.data(), ba.size() * sizeof(BondState)), 0);
  EXPECT_EQ(a.neighbours().pairFs, b.neighbours().pairFs);
  EXPECT_EQ(a.ledger().bondStrain, b.ledger().bondStrain);
  EXPECT_EQ(a.ledger().residual(), b.ledger().residual());
}

TEST(Restore, InconsistentStateIsRefused) {
  World a;
  pushedPile(a);
  ASSERT_EQ(a.cycle(10), Status::Ok);
  WorldState s = stateOf(a);
  s.lists.pairJ[0] = 100000; // a partner that does not exist
  World b;
  EXPECT_EQ(b.restore(std::move(s)), Status::InvalidInput);
  EXPECT_NE(b.lastError().find("neighbour lists"), std::string::npos);
  WorldState t = stateOf(a);
  t.particles.vx.pop_back();
  EXPECT_EQ(b.restore(std::move(t)), Status::InvalidInput);
}

} // namespace
} // namespace vbox::test
