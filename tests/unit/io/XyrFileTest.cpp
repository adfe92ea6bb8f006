// Tests of runtime/io/XyrFile: EXP then LOAD gives back exactly the same x, y, r and group.
#include "io/XyrFile.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

using namespace vbox::io;

TEST(XyrFile, ExportThenLoadIsExact) {
  FrameData f;
  f.groupNames = {"ball_rand", "bom"};
  f.addParticle(1, 0.1, 1.0 / 3.0, 60.0, 0, 0);
  f.addParticle(2, 40000.00000000001, 2e-7, 79.99999999999999, 0, 1);
  f.addParticle(3, -5.5, 7.25, 1e-3, 0, 1);
  std::string dir = ::testing::TempDir() + "vbox_xyr" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  ASSERT_TRUE(writeXyr(f.view().particles, f.groupNames, {}, true, dir + "/init_xyr.dat").ok());
  std::vector<XyrRow> rows;
  ASSERT_TRUE(readXyr(dir + "/init_xyr.dat", rows).ok());
  ASSERT_EQ(rows.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(rows[i].x, f.x[i]);
    EXPECT_EQ(rows[i].y, f.y[i]);
    EXPECT_EQ(rows[i].r, f.radius[i]);
    EXPECT_EQ(rows[i].group, f.groupNames[static_cast<size_t>(f.group[i])]);
  }
}

TEST(XyrFile, SelectionAndPlainForm) {
  FrameData f;
  f.addParticle(1, 1, 2, 3);
  f.addParticle(2, 4, 5, 6);
  std::vector<std::uint32_t> only{1};
  EXPECT_EQ(formatXyr(f.view().particles, f.groupNames, only, false), "4 5 6\n");
  EXPECT_EQ(formatXyr(f.view().particles, f.groupNames, {}, false), "1 2 3\n4 5 6\n");
}

TEST(XyrFile, OtherProgramsFilesAndErrors) {
  std::vector<XyrRow> rows;
  ASSERT_TRUE(parseXyr("# from PFC\n1.0,2.0,0.5\n\n3\t4\t0.25 top\n", "pfc.dat", rows).ok());
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].r, 0.25);
  EXPECT_EQ(rows[1].group, "top");
  EXPECT_EQ(parseXyr("1 2\n", "a.dat", rows).message(), "'a.dat': line 1: expected 'x y r' or 'x y r group', found 2 values");
  EXPECT_EQ(parseXyr("1 2 3\n1 y 3\n", "a.dat", rows).message(), "'a.dat': line 2: 'y' is not a number");
  EXPECT_EQ(parseXyr("1 2 0\n", "a.dat", rows).message(), "'a.dat': line 1: radius 0 is not positive");
}
