// Tests of runtime/io/WorldCheckpoint: a running World's arrays, history and values survive
// SAV bytes exactly, and the same state gives the same bytes.
#include "io/WorldCheckpoint.h"

#include <gtest/gtest.h>

#include <cstring>

using namespace vbox;

namespace {

/// A small bonded pile on a floor, settled for a few hundred steps so that contacts carry
/// shear history, bonds carry force, and the ledger has sums.
World smallPile() {
  World w;
  ExecutionPlan plan;
  plan.threads = 1;
  w.setPlan(plan);
  Material m;
  m.density = 2500;
  m.kn = 1e9;
  m.ks = 1e9;
  m.fric = 0.3;
  m.damp = 0.2;
  m.model = VBOX_MODEL_LINEAR;
  w.setDefaultMaterial(m);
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
  EXPECT_EQ(a[0], w.bonds()[0].a);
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
