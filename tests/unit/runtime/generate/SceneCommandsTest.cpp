// Tests of runtime/generate/SceneCommands: the scene commands on a real World — all or
// nothing on errors, BOX, groups, ids, EXP/LOAD through the World, DEL by range.
#include "generate/SceneCommands.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

using namespace vbox;

namespace {

/// The push scene's BOX, as World::setBox takes it (xmin, ymin, xmax, ymax).
void pushBox(World& world) { ASSERT_EQ(world.setBox(0.0, 0.0, 41000.0, 11000.0), Status::Ok); }

GenRequest genRequest(double x0, double x1, double y0, double y1) {
  GenRequest req;
  req.num = 100000;
  req.radii = {60.0, 80.0};
  req.xMin = x0;
  req.xMax = x1;
  req.yMin = y0;
  req.yMax = y1;
  return req;
}

std::filesystem::path tempDir() {
  const auto dir = std::filesystem::temp_directory_path() / "vbox_scenecommands_test";
  std::filesystem::create_directories(dir);
  return dir;
}

} // namespace

TEST(SceneCommands, GenFillsAroundAGLineBase) {
  // extens_rigid.py: a GLINE base row, then GEN over it; nothing may overlap the row.
  World world;
  pushBox(world);
  GLineRequest row;
  row.x1 = 10000.0;
  row.y1 = 1000.0;
  row.x2 = 20000.0;
  row.y2 = 1000.0;
  row.radius = 80.0;
  Created base;
  ASSERT_EQ(runGLine(world, row, groupFor(world, "bom_wall2"), base), Status::Ok);
  EXPECT_EQ(base.indices.size(), 63u);

  Random random;
  Created gen;
  ASSERT_EQ(runGen(world, random, genRequest(10000.0, 20000.0, 900.0, 3000.0),
                   groupFor(world, "ball_rand"), gen),
            Status::Ok);
  EXPECT_TRUE(gen.full);
  // 10 km × 2.1 km at a packing fraction of 0.59 with a mean disk area of π·5000 m²: about
  // 790 disks, less the strip the row takes.
  EXPECT_GT(gen.indices.size(), 650u);
  EXPECT_LT(gen.indices.size(), 800u);
  const ParticleStore& p = world.particles();
  ASSERT_EQ(p.size(), 63u + gen.indices.size());
  EXPECT_EQ(gen.indices.front(), 63u);
  for (std::uint32_t i : gen.indices) {
    ASSERT_EQ(p.group[i], 1);
    for (std::uint32_t k : base.indices) {
      const double dx = p.x[i] - p.x[k], dy = p.y[i] - p.y[k], s = p.radius[i] + p.radius[k];
      ASSERT_GE(dx * dx + dy * dy, s * s);
    }
  }
}

TEST(SceneCommands, GenOutsideBoxCreatesNothing) {
  World world;
  pushBox(world);
  Random random;
  Created out;
  EXPECT_EQ(runGen(world, random, genRequest(40000.0, 42000.0, 100.0, 1000.0), kNoGroup, out),
            Status::InvalidInput);
  EXPECT_EQ(world.particles().size(), 0u);
  EXPECT_NE(world.lastError().find("made by GEN have their centre outside BOX [0, 41000] x "
                                   "[0, 11000]"),
            std::string::npos);
  EXPECT_EQ(runGen(world, random, genRequest(100.0, 50.0, 100.0, 1000.0), kNoGroup, out),
            Status::InvalidInput);
  EXPECT_EQ(world.lastError(), "GEN x (100 50) is empty: the first bound must be below the second");
}

TEST(SceneCommands, BallIdsFollowTheRule) {
  World world;
  Created out;
  ASSERT_EQ(runBall(world, BallRequest{0, 2.0, 0.5, 0.5}, kNoGroup, out), Status::Ok);
  EXPECT_EQ(world.particles().id[out.indices[0]], 0u);
  ASSERT_EQ(runBall(world, BallRequest{1, 4.0, 0.5, 0.5}, kNoGroup, out), Status::Ok);
  EXPECT_EQ(runBall(world, BallRequest{1, 6.0, 0.5, 0.5}, kNoGroup, out), Status::InvalidInput);
  EXPECT_EQ(world.lastError(),
            "BALL ID 1 is already the id of another particle; the next free id is 2");
  EXPECT_EQ(runBall(world, BallRequest{9, 6.0, 0.5, 0.5}, kNoGroup, out), Status::InvalidInput);
  EXPECT_EQ(world.lastError(), "BALL ID 9 is above the next free id 2; give BALL IDs in order from 2");
  // After DEL, the freed id can be given again.
  Selector first;
  ASSERT_FALSE(first.addBox(Interval{0.0, 3.0}, std::nullopt));
  std::size_t deleted = 0;
  ASSERT_EQ(runDelete(world, first, deleted), Status::Ok);
  EXPECT_EQ(deleted, 1u);
  ASSERT_EQ(runBall(world, BallRequest{0, 2.0, 0.5, 0.5}, kNoGroup, out), Status::Ok);
  EXPECT_EQ(world.particles().id[out.indices[0]], 0u);
  ASSERT_EQ(world.particles().size(), 2u);
}

TEST(SceneCommands, DeleteAboveFourKilometres) {
  // push.py: DEL RANGE y 4000.0 999000.0 after settling.
  World world;
  pushBox(world);
  Random random;
  Created gen;
  ASSERT_EQ(runGen(world, random, genRequest(10.0, 10000.0, 10.0, 8000.0), kNoGroup, gen),
            Status::Ok);
  std::size_t above = 0;
  for (double y : world.particles().y)
    above += y >= 4000.0;
  Selector range;
  ASSERT_FALSE(range.addBox(std::nullopt, Interval{4000.0, 999000.0}));
  std::size_t deleted = 0;
  ASSERT_EQ(runDelete(world, range, deleted), Status::Ok);
  EXPECT_EQ(deleted, above);
  EXPECT_GT(deleted, 1000u);
  for (double y : world.particles().y)
    ASSERT_LT(y, 4000.0);
}

TEST(SceneCommands, ExpThenLoadIntoANewWorldIsExact) {
  World world;
  pushBox(world);
  Random random;
  Created gen;
  ASSERT_EQ(runGen(world, random, genRequest(10.0, 4000.0, 10.0, 2000.0),
                   groupFor(world, "ball_rand"), gen),
            Status::Ok);
  const std::string path = (tempDir() / "init_xyr.dat").string();
  Selector all;
  std::size_t written = 0;
  ASSERT_EQ(runExport(world, path, all, true, written), Status::Ok);
  EXPECT_EQ(written, world.particles().size());

  World loaded;
  ASSERT_EQ(groupFor(loaded, "other"), 0); // the file's group lands at index 1 here
  Created in;
  ASSERT_EQ(runLoad(loaded, path, LoadRequest{}, in), Status::Ok);
  const ParticleStore& a = world.particles();
  const ParticleStore& b = loaded.particles();
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(b.x[i], a.x[i]);
    ASSERT_EQ(b.y[i], a.y[i]);
    ASSERT_EQ(b.radius[i], a.radius[i]);
    ASSERT_EQ(b.group[i], 1);
  }
  EXPECT_EQ(b.groupNames()[1], "ball_rand");
}

TEST(SceneCommands, LoadErrorsComeWithFileLineAndCreateNothing) {
  const std::string path = (tempDir() / "bad_xyr.dat").string();
  {
    std::ofstream f(path);
    f << "100 100 60 Sed\n100 300 -60\n200 abc 60\n";
  }
  World world;
  Created out;
  EXPECT_EQ(runLoad(world, path, LoadRequest{}, out), Status::InvalidInput);
  EXPECT_EQ(world.particles().size(), 0u);
  EXPECT_EQ(world.lastError(), path + ":2:9: radius -60 must be positive\n" + path +
                                   ":3:5: y value 'abc' is not a number");
  EXPECT_EQ(runLoad(world, path + ".missing", LoadRequest{}, out), Status::Io);
}

TEST(SceneCommands, LoadGroupsMatchCaseInsensitivelyAndRespectBox) {
  const std::string path = (tempDir() / "groups_xyr.dat").string();
  {
    std::ofstream f(path);
    f << "100 100 60 SED\n300 100 60 sed\n500 100 60\n";
  }
  World world;
  pushBox(world);
  const std::int32_t sed = groupFor(world, "sed");
  Created out;
  ASSERT_EQ(runLoad(world, path, LoadRequest{}, out), Status::Ok);
  const ParticleStore& p = world.particles();
  EXPECT_EQ(p.group, (std::vector<std::int32_t>{sed, sed, kNoGroup}));
  EXPECT_EQ(p.groupNames().size(), 1u);

  LoadRequest far;
  far.scale = 100.0; // x = 50000 is outside the 41 km box
  EXPECT_EQ(runLoad(world, path, far, out), Status::InvalidInput);
  EXPECT_EQ(p.size(), 3u);
  EXPECT_NE(world.lastError().find("made by LOAD"), std::string::npos);
}

TEST(SceneCommands, RangeWithAnUnknownGroupIsAnError) {
  World world;
  Selector range;
  ASSERT_FALSE(range.addGroup("struct1"));
  Selection picked;
  EXPECT_EQ(selectParticles(world, range, picked), Status::InvalidInput);
  EXPECT_NE(world.lastError().find("group 'struct1' is used in RANGE"), std::string::npos);
}
