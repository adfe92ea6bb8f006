// Tests of runtime/io/WorldCheckpoint: a running World's arrays, history and values survive
// SAV bytes exactly, and the same state gives the same bytes.
#include "io/History.h"
#include "io/WorldCheckpoint.h"
#include "../runtime/TestScenes.h"

#include <gtest/gtest.h>
#include <xxhash.h>

#include <cstring>

using namespace vbox;

namespace {

/// A small bonded pile on a floor, settled for a few hundred steps so that contacts carry
/// shear history, bonds carry force, and the ledger has sums.
World smallPile() {
  World w;
  test::runOnOneThread(w);
  w.setDefaultMaterial(test::linear(2500, 1e9, 1e9, 0.3, 0.2));
  EXPECT_EQ(w.setBox(-10, -10, 210, 210), Status::Ok);
  EXPECT_EQ(w.createWall(0, 0, 0, 200, 0, 1e9, 1e9, 0.3), Status::Ok);
  std::int32_t g = w.particles().groupIndex("layer");
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 10; ++col) {
      std::uint64_t id = 0;
      EXPECT_EQ(w.addParticle(10 + 20 * col + (row % 2) * 10, 10 + 17.3 * row, 10, row < 2 ? g : -1, &id), Status::Ok);
    }
  EXPECT_EQ(w.setTimeStep(1e-4), Status::Ok);
  EXPECT_EQ(w.setGravity(0, -9.8), Status::Ok);
  EXPECT_EQ(w.cycle(200), Status::Ok) << w.lastError();
  Selection all(w.particles().size());
  for (std::uint32_t i = 0; i < all.size(); ++i)
    all[i] = i;
  EXPECT_EQ(w.createContactBonds(all, 1e6, 1e6, 0.5, 1.0), Status::Ok) << w.lastError();
  EXPECT_EQ(w.cycle(200), Status::Ok) << w.lastError();
  return w;
}

template <typename T> bool sameBytes(const std::vector<T> &a, const std::vector<T> &b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

} // namespace

TEST(WorldCheckpoint, EveryArrayAndValueSurvivesTheBytes) {
  World w = smallPile();
  io::Checkpoint c = io::captureWorld(w, {1, 2, 3, 4});
  io::Checkpoint d;
  io::IoStatus s = io::decodeCheckpoint(io::encodeCheckpoint(c), "pile.sav", d);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(d.step, 400u);
  EXPECT_EQ(d.time, w.time());
  EXPECT_EQ(d.features, w.features());
  EXPECT_EQ(d.rngState, (std::array<std::uint64_t, 4>{1, 2, 3, 4}));

  ParticleStore p;
  ASSERT_TRUE(io::restoreParticleStore(d, "pile.sav", p).ok());
  const ParticleStore &q = w.particles();
  EXPECT_TRUE(sameBytes(p.x, q.x));
  EXPECT_TRUE(sameBytes(p.vy, q.vy));
  EXPECT_TRUE(sameBytes(p.spin, q.spin));
  EXPECT_TRUE(sameBytes(p.moment, q.moment));
  EXPECT_TRUE(sameBytes(p.mass, q.mass));
  EXPECT_TRUE(sameBytes(p.id, q.id));
  EXPECT_TRUE(sameBytes(p.group, q.group));
  EXPECT_EQ(p.groupNames(), q.groupNames());
  EXPECT_EQ(p.findGroup("layer"), q.findGroup("layer"));

  ASSERT_GT(w.bonds().size(), 10u);
  std::vector<double> fs;
  ASSERT_TRUE(d.table(io::kSavPairs)->get("fs", fs, "pile.sav").ok());
  EXPECT_TRUE(sameBytes(fs, w.neighbours().pairFs)) << "shear history is kept";
  bool someHistory = false;
  for (double v : fs)
    someHistory |= v != 0.0;
  EXPECT_TRUE(someHistory);
  std::vector<std::uint32_t> a;
  ASSERT_TRUE(d.table(io::kSavBonds)->get("a", a, "pile.sav").ok());
  EXPECT_EQ(a[0], w.bonds().cold[0].a);
  std::vector<double> travelled;
  ASSERT_TRUE(d.table(io::kSavWalls)->get("travelled", travelled, "pile.sav").ok());
  double nextId = 0, initial = 0;
  ASSERT_TRUE(d.value("next_id", nextId, "pile.sav").ok());
  EXPECT_EQ(nextId, 40.0);
  ASSERT_TRUE(d.value("ledger_initial", initial, "pile.sav").ok());
  EXPECT_EQ(initial, w.ledger().initial);
}

TEST(WorldCheckpoint, SameStateSameBytes) {
  EXPECT_EQ(io::encodeCheckpoint(io::captureWorld(smallPile(), {})),
            io::encodeCheckpoint(io::captureWorld(smallPile(), {})));
}

TEST(WorldCheckpoint, MissingColumnIsNamed) {
  io::Checkpoint c = io::captureWorld(smallPile(), {});
  c.tables[0] = io::SavTable(io::kSavParticles, 0);
  ParticleStore p;
  EXPECT_EQ(io::restoreParticleStore(c, "old.sav", p).message(), "'old.sav': table 'particles' has no column 'id'");
}

namespace {

/// smallPile() with a side wall pushing the pile, cycled until the lists are due for a rebuild
/// at the next step (the state a SAV between two steps most easily gets wrong). Particles are
/// re-sorted at every build, so a rebuild one step late changes the summation order.
World pushedPileDueForRebuild() {
  World w = smallPile();
  ExecutionPlan plan = w.plan();
  plan.resortEvery = 1;
  w.setPlan(plan);
  EXPECT_EQ(w.createWall(1, 0, 200, 0, 0, 1e9, 1e9, 0.3), Status::Ok);
  EXPECT_EQ(w.setWallVelocity(1, 20.0, 0.0), Status::Ok);
  int k = 0;
  do
    EXPECT_EQ(w.cycle(1), Status::Ok) << w.lastError();
  while (!w.listsDirty() && ++k < 5000);
  EXPECT_TRUE(w.listsDirty());
  return w;
}

/// The checkpoint of `w` through its bytes, restored into a fresh world with the same plan.
World resumed(const World &w) {
  io::Checkpoint d;
  io::IoStatus s = io::decodeCheckpoint(io::encodeCheckpoint(io::captureWorld(w, {})), "mid.sav", d);
  EXPECT_TRUE(s.ok()) << s.message();
  WorldState state;
  s = io::restoreWorldState(d, "mid.sav", state);
  EXPECT_TRUE(s.ok()) << s.message();
  World r;
  r.setPlan(w.plan());
  EXPECT_EQ(r.restore(std::move(state)), Status::Ok) << r.lastError();
  return r;
}

} // namespace

TEST(WorldCheckpoint, ResumeThroughTheBytesContinuesBitForBit) {
  World w = pushedPileDueForRebuild();
  World r = resumed(w);
  EXPECT_TRUE(r.listsDirty());
  EXPECT_EQ(r.walls().builtX1(), w.walls().builtX1());
  EXPECT_EQ(r.walls().movedX(1), w.walls().movedX(1));
  EXPECT_GT(r.walls().movedX(1), 0.0);
  EXPECT_EQ(r.ledger().gravityStart, w.ledger().gravityStart);
  EXPECT_EQ(io::wallForce(r, 0), io::wallForce(w, 0)) << "the last step's forces are kept";
  EXPECT_LT(io::wallForce(r, 0)[1], 0.0);
  for (World *x : {&w, &r})
    ASSERT_EQ(x->cycle(300), Status::Ok) << x->lastError();
  EXPECT_TRUE(sameBytes(r.particles().x, w.particles().x));
  EXPECT_TRUE(sameBytes(r.particles().y, w.particles().y));
  EXPECT_TRUE(sameBytes(r.particles().spin, w.particles().spin));
  EXPECT_TRUE(sameBytes(r.neighbours().pairFs, w.neighbours().pairFs));
  EXPECT_EQ(r.neighbours().builds(), w.neighbours().builds());
  EXPECT_EQ(r.walls().movedX(1), w.walls().movedX(1));
  EXPECT_EQ(r.walls().travelled(1), w.walls().travelled(1));
  EXPECT_EQ(r.ledger().residual(), w.ledger().residual());
  EXPECT_EQ(r.ledger().relativeResidual(), w.ledger().relativeResidual());
}

TEST(WorldCheckpoint, OlderFormatIsReadButNotResumed) {
  // A version-1 file: the bytes of today's writer with the version field set to 1 and the
  // checksum made valid again, as an earlier vboxc would have written them.
  std::string bytes = io::encodeCheckpoint(io::captureWorld(smallPile(), {}));
  const std::uint32_t one = 1;
  std::memcpy(bytes.data() + 8, &one, 4);
  const std::uint64_t sum = XXH3_64bits(bytes.data(), bytes.size() - 16);
  std::memcpy(bytes.data() + bytes.size() - 8, &sum, 8);
  io::Checkpoint d;
  io::IoStatus s = io::decodeCheckpoint(bytes, "old.sav", d);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(d.version, 1u);
  WorldState state;
  EXPECT_EQ(io::restoreWorldState(d, "old.sav", state).message(),
            "'old.sav': checkpoint format version 1 (an earlier vboxc) lacks state an exact resume needs "
            "(the walls' nodes at the last list build, the list rebuild flag); this program resumes "
            "version 2 only: run the scene that wrote it again with this vboxc");
}

TEST(WorldCheckpoint, WallColoursKeepTheLastOfEachWall) {
  io::Checkpoint d;
  const std::string bytes = io::encodeCheckpoint(io::captureWorld(smallPile(), {}, {{1, 3}, {2, 5}, {1, 7}}));
  ASSERT_TRUE(io::decodeCheckpoint(bytes, "c.sav", d).ok());
  io::WallColours colours;
  ASSERT_TRUE(io::restoreWallColours(d, "c.sav", colours).ok());
  EXPECT_EQ(colours, (io::WallColours{{1, 7}, {2, 5}}));
}
