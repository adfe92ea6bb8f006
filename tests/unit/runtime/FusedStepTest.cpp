// One loop per step (World::stepOnce, docs/performance.md "One loop per step"): steps that
// integrate each chunk right after the forces of the chunks up to it give the bits of the two
// loops, also on scenes where the deep-contact guard triggers, counts and stops, on 1, 2 and 3
// threads (on several, the team's chained loop: each thread its share's forces, then their
// integrations).
#include "TestScenes.h"

namespace vbox::test {
namespace {

ExecutionPlan planOf(bool fuse, int threads, uint64_t chunkSize) {
  ExecutionPlan plan;
  plan.threads = threads;
  plan.chunkSize = chunkSize;
  plan.fuseSteps = fuse;
  return plan;
}

struct StepRun {
  Status status = Status::Ok;
  std::string error;
  uint64_t step = 0, fused = 0;
  ParticleStore p;
  DeepOverlapReport deep;
  std::vector<std::string> warnings;
  double kinetic = 0.0, residual = 0.0;
};

void expectSameRun(const StepRun &a, const StepRun &b, const char *what) {
  EXPECT_EQ(a.status, b.status) << what;
  EXPECT_EQ(a.error, b.error) << what;
  EXPECT_EQ(a.step, b.step) << what;
  EXPECT_TRUE(sameBits(a.p.x, b.p.x)) << what;
  EXPECT_TRUE(sameBits(a.p.y, b.p.y)) << what;
  EXPECT_TRUE(sameBits(a.p.vx, b.p.vx)) << what;
  EXPECT_TRUE(sameBits(a.p.vy, b.p.vy)) << what;
  EXPECT_TRUE(sameBits(a.p.spin, b.p.spin)) << what;
  EXPECT_TRUE(sameBits(a.p.id, b.p.id)) << what;
  EXPECT_EQ(a.deep.contacts, b.deep.contacts) << what;
  EXPECT_EQ(a.deep.deepestRatio, b.deep.deepestRatio) << what;
  EXPECT_EQ(a.deep.deepestStep, b.deep.deepestStep) << what;
  EXPECT_EQ(a.deep.largestStepRatio, b.deep.largestStepRatio) << what;
  EXPECT_EQ(a.warnings, b.warnings) << what;
  EXPECT_EQ(a.kinetic, b.kinetic) << what;
  EXPECT_EQ(a.residual, b.residual) << what;
}

StepRun finish(World &w, Status status, std::vector<std::string> warnings) {
  StepRun r;
  r.status = status;
  r.error = status == Status::Ok ? "" : w.lastError();
  r.step = w.step();
  r.fused = w.fusedSteps();
  r.p = w.particles();
  r.deep = w.deepOverlaps();
  r.warnings = std::move(warnings);
  r.kinetic = w.ledger().kinetic;
  r.residual = w.ledger().residual();
  return r;
}

// A fixed lattice of 1,200 disks (radius 0.5 m, 0.1 m apart; chunks of 100) and three free
// disks dropped under 1,000 m/s^2 from `drop` above balls of its top row, in three chunks.
// They bounce: every impact goes past R/2 while closing by more than R/20 a step (the force
// kernel's trigger); near the tops of the bounces nothing is fast enough for that, and the
// steps are fused again once the tracking is over.
StepRun latticeImpacts(double drop, bool fuse, int threads, uint64_t steps) {
  World w;
  w.setPlan(planOf(fuse, threads, 100));
  Material m = linear(2500.0, 2e8, 2e8, 0.3);
  addStaggeredRows(w, 40, 30, 1.0, 1.1, m, [](int, int) { return 0.5; });
  EXPECT_EQ(w.fix(all(w), VBOX_FIX_X | VBOX_FIX_Y | VBOX_FIX_SPIN), Status::Ok);
  const double top = 1.0 + 1.1 * 29 + 1.0; // where a ball resting on the top row has its centre
  const int column[3] = {5, 20, 33};
  for (int k = 0; k < 3; ++k)
    addBall(w, 1.3 + 1.1 * column[k], top + drop, 0.5, m);
  EXPECT_EQ(w.setGravity(0.0, -1000.0), Status::Ok);
  EXPECT_EQ(w.setTimeStep(1e-3), Status::Ok);
  std::vector<std::string> warnings;
  w.setWarningHook([&](const std::string &message) { warnings.push_back(message); });
  Status status = w.cycle(steps);
  return finish(w, status, std::move(warnings));
}

// Falls of 1.8 m reach 60 m/s: physically deep contacts, counted and warned once, not stopped.
TEST(FusedStep, DeepImpactsGiveTheTwoLoopsBits) {
  StepRun fused2 = latticeImpacts(1.8, true, 2, 600);
  ASSERT_EQ(fused2.status, Status::Ok) << fused2.error;
  EXPECT_EQ(fused2.deep.contacts, 3u);
  EXPECT_GT(fused2.deep.deepestRatio, 0.5);
  ASSERT_EQ(fused2.warnings.size(), 1u);
  // Both kinds of step ran: fused at rest and near the tops, two loops while tracking.
  EXPECT_GT(fused2.fused, 80u); // 113: 13 before the first impact, then near the tops
  EXPECT_LT(fused2.fused, 200u);
  StepRun loops2 = latticeImpacts(1.8, false, 2, 600);
  EXPECT_EQ(loops2.fused, 0u);
  expectSameRun(fused2, loops2, "fused against two loops, 2 threads");
  expectSameRun(fused2, latticeImpacts(1.8, true, 1, 600), "fused, 2 threads against 1");
  expectSameRun(fused2, latticeImpacts(1.8, false, 1, 600), "fused against two loops, 1 thread");
  StepRun fused3 = latticeImpacts(1.8, true, 3, 600);
  EXPECT_EQ(fused3.fused, fused2.fused);
  expectSameRun(fused3, loops2, "fused, 3 threads against two loops");
}

// A fall of 20 m reaches 200 m/s: the centre would reach the other ball within a step, so the
// guard stops the run with the last good state. The steps of the start of the fall are fused.
TEST(FusedStep, StopByTheDeepContactGuardIsTheTwoLoops) {
  StepRun fused2 = latticeImpacts(20.0, true, 2, 600);
  ASSERT_EQ(fused2.status, Status::Instability);
  EXPECT_NE(fused2.error.find("its centre reaches the other body within a step"),
            std::string::npos)
      << fused2.error;
  EXPECT_GT(fused2.fused, 0u);
  expectSameRun(fused2, latticeImpacts(20.0, false, 2, 600), "fused against two loops");
  expectSameRun(fused2, latticeImpacts(20.0, true, 1, 600), "fused, 2 threads against 1");
  expectSameRun(fused2, latticeImpacts(20.0, true, 3, 600), "fused, 3 threads against 2");
}

// A stop after more than 1,000 steps of one run hands over the state the run had after step
// 1,000 (the last good state is copied every 1,000 steps while the run goes on): a fall of
// 720 m reaches its impact after about 1,200 steps, at 1,200 m/s.
TEST(FusedStep, StopPastAThousandStepsRestoresTheThousandthStep) {
  StepRun stopped = latticeImpacts(720.0, true, 2, 2000);
  ASSERT_EQ(stopped.status, Status::Instability);
  EXPECT_NE(stopped.error.find("instability at step 12"), std::string::npos) << stopped.error;
  EXPECT_EQ(stopped.step, 1000u);
  StepRun thousand = latticeImpacts(720.0, true, 2, 1000);
  ASSERT_EQ(thousand.status, Status::Ok) << thousand.error;
  EXPECT_TRUE(sameBits(stopped.p.x, thousand.p.x));
  EXPECT_TRUE(sameBits(stopped.p.y, thousand.p.y));
  EXPECT_TRUE(sameBits(stopped.p.vx, thousand.p.vx));
  EXPECT_TRUE(sameBits(stopped.p.vy, thousand.p.vy));
  EXPECT_TRUE(sameBits(stopped.p.id, thousand.p.id));
  EXPECT_EQ(stopped.kinetic, thousand.kinetic);
  EXPECT_EQ(stopped.residual, thousand.residual);
  expectSameRun(stopped, latticeImpacts(720.0, true, 1, 2000), "2 threads against 1");
}

// A settling pile of 480 free disks (chunks of 64, 8 of them): every pair across a chunk
// boundary moves, so a chunk integrated before a later chunk's forces would show.
StepRun settlingPile(bool fuse, int threads) {
  World w;
  w.setPlan(planOf(fuse, threads, 64));
  openBox(w, 46.0, 60.0, 1e7, 0.3);
  Material m = linear(2500.0, 1e7, 1e7, 0.3, 0.2);
  addStaggeredRows(w, 40, 12, 1.0, 1.05, m, jitteredRadius);
  EXPECT_EQ(w.setGravity(0.0, -9.8), Status::Ok);
  EXPECT_EQ(w.setTimeStep(1e-3), Status::Ok);
  Status status = w.cycle(1500);
  return finish(w, status, {});
}

// The chunks a fused step's integration of chunk c waits for: from the lowest chunk with a
// row that has a partner in c, found here from the rows themselves (pairOffset, pairJ).
TEST(FusedStep, ChunkNeedsAreTheLowestChunksReachingIn) {
  World w;
  w.setPlan(planOf(true, 2, 64));
  openBox(w, 46.0, 60.0, 1e7, 0.3);
  Material m = linear(2500.0, 1e7, 1e7, 0.3, 0.2);
  addStaggeredRows(w, 40, 12, 1.0, 1.05, m, jitteredRadius);
  EXPECT_EQ(w.setGravity(0.0, -9.8), Status::Ok);
  EXPECT_EQ(w.setTimeStep(1e-3), Status::Ok);
  for (int run = 0; run < 3; ++run) {
    ASSERT_EQ(w.cycle(300), Status::Ok);
    const std::vector<uint64_t> &begin = w.kernelChunks();
    const VerletList &list = w.neighbours();
    const uint64_t nChunks = begin.size() - 1;
    auto chunkOf = [&](uint64_t i) {
      uint64_t c = 0;
      while (begin[c + 1] <= i)
        ++c;
      return c;
    };
    std::vector<uint64_t> expected(nChunks);
    for (uint64_t c = 0; c < nChunks; ++c)
      expected[c] = c;
    uint64_t below = 0; // pairs whose row is in a lower chunk than the partner
    for (uint64_t i = 0; i < begin.back(); ++i)
      for (uint32_t k = list.pairOffset[i]; k < list.pairOffset[i + 1]; ++k) {
        const uint64_t cj = chunkOf(list.pairJ[k]), ci = chunkOf(i);
        expected[cj] = std::min(expected[cj], ci);
        below += ci < cj;
      }
    EXPECT_GT(below, 0u) << "the pile has pairs across chunk boundaries";
    EXPECT_EQ(w.kernelChunkNeeds(), expected) << "after run " << run;
  }
}

TEST(FusedStep, SettlingPileGivesTheTwoLoopsBits) {
  StepRun fused2 = settlingPile(true, 2);
  ASSERT_EQ(fused2.status, Status::Ok) << fused2.error;
  EXPECT_EQ(fused2.fused, 1500u);
  EXPECT_EQ(fused2.p.size(), 480u);
  expectSameRun(fused2, settlingPile(false, 2), "fused against two loops, 2 threads");
  expectSameRun(fused2, settlingPile(true, 1), "fused, 2 threads against 1");
  StepRun fused3 = settlingPile(true, 3);
  EXPECT_EQ(fused3.fused, 1500u);
  expectSameRun(fused3, settlingPile(false, 3), "fused against two loops, 3 threads");
}

} // namespace
} // namespace vbox::test
