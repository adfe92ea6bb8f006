//===- SourceManagerTest.cpp - buffers and line/column decoding -----------===//
#include "SourceManager.h"

#include <gtest/gtest.h>

using namespace vbox;

TEST(SourceManager, DecodesLineAndColumnAcrossBuffers) {
  SourceManager sm;
  FileId a = sm.addBuffer("a.py", "START\nSET DT 5e-2\r\nSTOP");
  FileId b = sm.addBuffer("b.py", "x");
  PresumedLoc p = sm.decode(sm.locFor(a, 13)); // the 5 of 5e-2
  EXPECT_EQ(p.file, "a.py");
  EXPECT_EQ(p.line, 2u);
  EXPECT_EQ(p.column, 8u);
  EXPECT_EQ(sm.lineText(sm.locFor(a, 13)), "SET DT 5e-2");
  EXPECT_EQ(sm.fileOf(sm.locFor(b, 0)), b);
  EXPECT_EQ(sm.decode(sm.locFor(b, 0)).file, "b.py");
  EXPECT_EQ(sm.decode(sm.locFor(a, 19)).line, 3u);
  EXPECT_EQ(sm.text({sm.locFor(a, 6), sm.locFor(a, 9)}), "SET");
}

TEST(SourceManager, InvalidLocationDecodesToNothing) {
  SourceManager sm;
  sm.addBuffer("a.py", "START");
  EXPECT_FALSE(SourceLoc().isValid());
  EXPECT_EQ(sm.decode(SourceLoc()).line, 0u);
}

TEST(SourceManager, RefusesDirectoriesAndDevices) {
  SourceManager sm;
  std::string why;
  EXPECT_FALSE(sm.addFile("/", &why));
  EXPECT_EQ(why, "it is a directory");
  EXPECT_FALSE(sm.addFile("/dev/zero", &why));
  EXPECT_EQ(why, "it is not a regular file");
  EXPECT_FALSE(sm.addFile("/no/such/file.py", &why));
  EXPECT_EQ(why, "No such file or directory");
}
