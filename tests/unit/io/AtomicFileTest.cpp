// Tests of runtime/io/AtomicFile: atomic replacement, no leftovers, errors naming the file.
#include "io/AtomicFile.h"

#include <gtest/gtest.h>

#include <dirent.h>
#include <filesystem>
#include <string>
#include <unistd.h>

using namespace vbox::io;

namespace {

std::string freshDir(const std::string &name) {
  std::string dir = ::testing::TempDir() + "vbox_atomic_" + name + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

size_t entriesIn(const std::string &dir) {
  size_t n = 0;
  for ([[maybe_unused]] auto &e : std::filesystem::directory_iterator(dir))
    ++n;
  return n;
}

} // namespace

TEST(AtomicFile, WritesAndReplacesWholeContent) {
  std::string dir = freshDir("replace");
  std::string path = dir + "/a.txt";
  ASSERT_TRUE(writeFileAtomically(path, "first version\n").ok());
  ASSERT_TRUE(writeFileAtomically(path, "second\n").ok());
  std::string back;
  ASSERT_TRUE(readWholeFile(path, back).ok());
  EXPECT_EQ(back, "second\n");
  EXPECT_EQ(entriesIn(dir), 1u) << "no temporary file is left behind";
}

TEST(AtomicFile, UncommittedFileLeavesTargetUntouched) {
  std::string dir = freshDir("abandon");
  std::string path = dir + "/b.txt";
  ASSERT_TRUE(writeFileAtomically(path, "kept").ok());
  {
    AtomicFile f;
    ASSERT_TRUE(f.open(path).ok());
    ASSERT_TRUE(f.write("half a fil").ok());
    EXPECT_EQ(entriesIn(dir), 2u);
  } // destroyed without commit: as if the run was killed mid-write
  std::string back;
  ASSERT_TRUE(readWholeFile(path, back).ok());
  EXPECT_EQ(back, "kept");
  EXPECT_EQ(entriesIn(dir), 1u);
}

TEST(AtomicFile, MissingDirectoryIsAnErrorNamingThePath) {
  std::string path = freshDir("missing") + "/no/such/dir/c.dat";
  IoStatus s = writeFileAtomically(path, "x");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.path(), path);
  EXPECT_NE(s.message().find(path), std::string::npos);
  EXPECT_NE(s.message().find("No such file or directory"), std::string::npos) << s.message();
  EXPECT_EQ(s.errnum(), ENOENT);
}

TEST(AtomicFile, ReadOfMissingFileNamesIt) {
  std::string back;
  IoStatus s = readWholeFile("/nonexistent/vbox.sav", back);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "cannot open '/nonexistent/vbox.sav': No such file or directory");
}

TEST(AtomicFile, MakeDirectoriesCreatesParents) {
  std::string dir = freshDir("mkdir") + "/data/ss";
  ASSERT_TRUE(makeDirectories(dir).ok());
  EXPECT_TRUE(std::filesystem::is_directory(dir));
  ASSERT_TRUE(makeDirectories(dir).ok()) << "existing directory is fine";
}

TEST(AtomicFile, SteppedNamesHaveTenDigits) {
  EXPECT_EQ(steppedFileName("data", "", 46000, ".sav"), "data/0000046000.sav");
  EXPECT_EQ(steppedFileName("out", "all_", 0, ".dat"), "out/all_0000000000.dat");
  EXPECT_EQ(steppedFileName("", "p_", 12345678901ull, ".vtu"), "p_12345678901.vtu");
}
