// Tests of runtime/io/DatFile: exact round trip, header, errors with line numbers.
#include "io/DatFile.h"

#include "io/AtomicFile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <unistd.h>

using namespace vbox::io;

namespace {

FrameData sampleFrame() {
  FrameData f;
  f.step = 46000;
  f.time = 2300.0000000000005;
  f.groupNames = {"ball_rand", "top"};
  f.addParticle(7, 0.1, 1.0 / 3.0, 60.0, 2, 0);
  f.addParticle(9, 40000.0, 9999.999999999998, 80.0, 9, 1);
  f.addParticle(11, -1e-300, 5e-324, 1e-3, 0, -1); // -1: in no group
  f.vx = {1.5, -2.0, 0.0};
  f.vy = {std::nextafter(1.0, 2.0), 0.0, -0.0};
  f.spin = {0.25, 1e10, -3.0};
  f.fx = {1e7, 2e7, 3e7};
  f.fy = {-1, -2, -3};
  f.fixFlags = {0, kFixX | kFixSpin, 7};
  f.walls.push_back(WallSegment{1, 10.0, 10000.0, 10.0, 10.0, 2.0, 0.0, 7});
  f.bonds.push_back(BondLink{0, 1, true, -12.5});
  f.bonds.push_back(BondLink{1, 2, false, 0.0});
  return f;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

} // namespace

TEST(DatFile, NameHasTenDigitStep) { EXPECT_EQ(datFileName("data", 46000), "data/all_0000046000.dat"); }

TEST(DatFile, HeaderNamesTheColumns) {
  FrameData f = sampleFrame();
  std::string text = formatDat(f.view());
  EXPECT_EQ(text.rfind("# vboxc particle data, format 1", 0), 0u);
  EXPECT_NE(text.find("\n# step 46000\n"), std::string::npos);
  EXPECT_NE(text.find("\n# groups ball_rand top\n"), std::string::npos);
  EXPECT_NE(text.find("\n#wall 1 10 10000 10 10 2 0 7\n"), std::string::npos);
  EXPECT_NE(text.find("\n#bond 7 9 1 -12.5\n"), std::string::npos);
  EXPECT_NE(text.find("\n# columns id x y r vx vy spin colour group fx fy fix\n"), std::string::npos);
  EXPECT_NE(text.find("\n7 0.1 0.3333333333333333 60 1.5 1.0000000000000002 0.25 2 0 1e+07 -1 0\n"),
            std::string::npos)
      << text;
}

TEST(DatFile, RoundTripIsBitExact) {
  FrameData f = sampleFrame();
  std::string dir = ::testing::TempDir() + "vbox_dat" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::string path = datFileName(dir, f.step);
  ASSERT_TRUE(writeDat(f.view(), path).ok());
  FrameData g;
  IoStatus s = readDat(path, g);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(g.step, 46000u);
  EXPECT_TRUE(sameBits(g.time, f.time));
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g.id, f.id);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(sameBits(g.x[i], f.x[i]));
    EXPECT_TRUE(sameBits(g.y[i], f.y[i]));
    EXPECT_TRUE(sameBits(g.radius[i], f.radius[i]));
    EXPECT_TRUE(sameBits(g.vx[i], f.vx[i]));
    EXPECT_TRUE(sameBits(g.vy[i], f.vy[i])) << i;
    EXPECT_TRUE(sameBits(g.spin[i], f.spin[i]));
  }
  EXPECT_EQ(g.colour, f.colour);
  EXPECT_EQ(g.group, f.group);
  EXPECT_EQ(g.fixFlags, f.fixFlags);
  EXPECT_EQ(g.groupNames, f.groupNames);
  ASSERT_EQ(g.walls.size(), 1u);
  EXPECT_EQ(g.walls[0].x1, 10.0);
  EXPECT_EQ(g.walls[0].y1, 10000.0);
  EXPECT_EQ(g.walls[0].vx, 2.0);
  EXPECT_EQ(g.walls[0].colour, 7);
  ASSERT_EQ(g.bonds.size(), 2u);
  EXPECT_EQ(g.bonds[0].a, 0u);
  EXPECT_EQ(g.bonds[0].b, 1u);
  EXPECT_TRUE(g.bonds[0].intact);
  EXPECT_EQ(g.bonds[0].normalForce, -12.5);
  EXPECT_FALSE(g.bonds[1].intact);
  EXPECT_EQ(formatDat(g.view()), formatDat(f.view())) << "same state, same bytes";
}

TEST(DatFile, StressColumnsAppearWhenComputed) {
  FrameData f = sampleFrame();
  f.sxx = {1e6, 2e6, 3e6};
  f.syy = {-1e6, -2e6, -3e6};
  f.sxy = {0.5, 0.25, 0.125};
  std::string text = formatDat(f.view());
  EXPECT_NE(text.find("# columns id x y r vx vy spin colour group fx fy fix sxx syy sxy\n"), std::string::npos);
  FrameData g;
  ASSERT_TRUE(parseDat(text, "mem", g).ok());
  EXPECT_EQ(g.syy, f.syy);
  EXPECT_EQ(g.sxy, f.sxy);
}

TEST(DatFile, HandWrittenMinimalFileReads) {
  FrameData g;
  IoStatus s = parseDat("# columns id x y r colour\n1 0 0 1 3\n2 2.5 0 1.5 7\n", "hand.dat", g);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g.x[1], 2.5);
  EXPECT_EQ(g.radius[1], 1.5);
  EXPECT_EQ(g.colour[1], 7);
}

TEST(DatFile, ErrorsNameFileAndLine) {
  FrameData g;
  IoStatus s = parseDat("# columns id x y r\n1 0 0 1\n2 0 zero 1\n", "bad.dat", g);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "'bad.dat': line 3: bad value 'zero' in column 3 (y)");

  s = parseDat("# columns id x y r\n1 0 0\n", "short.dat", g);
  EXPECT_EQ(s.message(), "'short.dat': line 2: expected 4 values, found 3");

  s = parseDat("1 0 0 1\n", "nohdr.dat", g);
  EXPECT_EQ(s.message(), "'nohdr.dat': line 1: particle data before the '# columns' line");

  s = parseDat("# vboxc particle data, format 9\n", "new.dat", g);
  EXPECT_EQ(s.message(), "'new.dat': line 1: format version 9 is newer than this program reads (1)");

  s = parseDat("# columns id x y r\n1 0 0 -1\n", "neg.dat", g);
  EXPECT_EQ(s.message(), "'neg.dat': line 2: bad value '-1' in column 4 (r)");

  s = parseDat("# columns id x y r\n1 0 0 1\n1 2 0 1\n", "dup.dat", g);
  EXPECT_EQ(s.message(), "'dup.dat': particle id 1 appears twice");

  s = parseDat("", "empty.dat", g);
  EXPECT_EQ(s.message(), "'empty.dat': not a particle data file (no '# columns' line)");
}
