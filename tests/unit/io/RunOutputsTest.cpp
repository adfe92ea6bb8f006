// Tests of runtime/io/RunOutputs: each output call of a run writes its file, readable back.
#include "io/RunOutputs.h"

#include "io/DatFile.h"
#include "io/SavFormat.h"
#include "../runtime/TestScenes.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

using namespace vbox;

TEST(RunOutputs, EachCallWritesItsFile) {
  World w;
  test::runOnOneThread(w);
  w.setDefaultMaterial(test::linear(2500, 1e8, 1e8));
  ASSERT_EQ(w.setBox(0, 0, 100, 50), Status::Ok);
  ASSERT_EQ(w.createWall(1, 0, 1, 100, 1, 1e8, 1e8, 0), Status::Ok);
  std::uint64_t id = 0;
  ASSERT_EQ(w.addParticle(50, 10, 5, -1, &id), Status::Ok);
  ASSERT_EQ(w.setTimeStep(1e-3), Status::Ok);
  ASSERT_EQ(w.cycle(10), Status::Ok);

  std::string dir = ::testing::TempDir() + "vbox_run" + std::to_string(::getpid()) + "/data";
  std::filesystem::remove_all(dir);
  io::RunOutputs out(dir);
  out.setWallColour(1, 7);
  ASSERT_TRUE(out.print(w).ok());
  ASSERT_TRUE(out.vtk(w).ok());
  ASSERT_TRUE(out.ps(w).ok());
  std::string saved;
  ASSERT_TRUE(out.save(w, {9, 8, 7, 6}, "", &saved).ok());
  EXPECT_EQ(saved, dir + "/0000000010.sav");

  io::FrameData f;
  ASSERT_TRUE(io::readDat(dir + "/all_0000000010.dat", f).ok());
  EXPECT_EQ(f.step, 10u);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f.x[0], w.particles().x[0]);
  EXPECT_EQ(f.y[0], w.particles().y[0]);
  ASSERT_EQ(f.walls.size(), 1u);
  EXPECT_EQ(f.walls[0].colour, 7);
  EXPECT_TRUE(std::filesystem::exists(dir + "/particles_0000000010.vtu"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/vbox.pvd"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/all_0000000010.ps"));
  io::Checkpoint c;
  ASSERT_TRUE(io::readCheckpoint(saved, c).ok());
  EXPECT_EQ(c.step, 10u);
  EXPECT_EQ(c.rngState[0], 9u);

  io::RunOutputs bad("/proc/vbox-cannot-create");
  io::IoStatus s = bad.print(w);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/proc/vbox-cannot-create"), std::string::npos) << s.message();
}
