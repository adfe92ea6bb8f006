// Tests of runtime/io/VtkWriter: deterministic bytes, XML layout, the .pvd rewrite and resume.
#include "io/VtkWriter.h"

#include "io/AtomicFile.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <unistd.h>

using namespace vbox::io;

namespace {

FrameData twoParticles(std::uint64_t step) {
  FrameData f;
  f.step = step;
  f.time = 0.05 * static_cast<double>(step);
  f.addParticle(1, 0, 0, 1);
  f.addParticle(2, 2, 0, 1);
  f.bonds.push_back(BondLink{0, 1, true, 3.0});
  return f;
}

std::string freshDir(const std::string &name) {
  std::string dir = ::testing::TempDir() + "vbox_vtk_" + name + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

} // namespace

TEST(VtkWriter, SameFrameSameBytes) {
  FrameData f = twoParticles(10);
  for (VtkEncoding e : {VtkEncoding::Raw, VtkEncoding::Zlib})
    EXPECT_EQ(formatParticlesVtu(f.view(), e), formatParticlesVtu(twoParticles(10).view(), e));
}

TEST(VtkWriter, DeclaresPointsCellsAndAppendedArrays) {
  FrameData f = twoParticles(10);
  std::string xml = formatParticlesVtu(f.view(), VtkEncoding::Raw);
  EXPECT_NE(xml.find("<Piece NumberOfPoints=\"2\" NumberOfCells=\"3\">"), std::string::npos);
  EXPECT_NE(xml.find("Name=\"radius\" format=\"appended\" offset="), std::string::npos);
  EXPECT_EQ(xml.find("compressor"), std::string::npos);
  EXPECT_NE(formatParticlesVtu(f.view(), VtkEncoding::Zlib).find("compressor=\"vtkZLibDataCompressor\""),
            std::string::npos);
  // Raw appended block of "radius": UInt64 byte count 16 then the two doubles 1.0.
  size_t at = xml.find("Name=\"radius\" format=\"appended\" offset=\"");
  size_t offset = std::stoul(xml.substr(xml.find("offset=\"", at) + 8));
  const std::string mark = "<AppendedData encoding=\"raw\">\n   _";
  size_t data = xml.find(mark) + mark.size();
  std::uint64_t bytes = 0;
  std::memcpy(&bytes, xml.data() + data + offset, 8);
  EXPECT_EQ(bytes, 16u);
  double r1 = 0;
  std::memcpy(&r1, xml.data() + data + offset + 8, 8);
  EXPECT_EQ(r1, 1.0);
}

TEST(VtkWriter, CollectionListsEveryFrameWithItsTime) {
  std::string dir = freshDir("pvd");
  PvdCollection pvd(dir);
  ASSERT_TRUE(pvd.addFrame(twoParticles(0).view()).ok());
  ASSERT_TRUE(pvd.addFrame(twoParticles(1000).view()).ok());
  std::string text;
  ASSERT_TRUE(readWholeFile(pvd.pvdPath(), text).ok());
  EXPECT_NE(text.find("<DataSet timestep=\"50\" part=\"0\" file=\"particles_0000001000.vtu\"/>"), std::string::npos)
      << text;
  EXPECT_NE(text.find("<DataSet timestep=\"50\" part=\"1\" file=\"walls_0000001000.vtu\"/>"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir + "/particles_0000000000.vtu"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/walls_0000001000.vtu"));
  EXPECT_EQ(pvd.frameCount(), 2u);
}

TEST(VtkWriter, ResumeKeepsFramesUpToTheCheckpoint) {
  std::string dir = freshDir("resume");
  {
    PvdCollection run(dir);
    for (std::uint64_t s : {0u, 1000u, 2000u, 3000u})
      ASSERT_TRUE(run.addFrame(twoParticles(s).view()).ok());
  }
  PvdCollection resumed(dir);
  ASSERT_TRUE(resumed.resumeFrom(2000).ok());
  EXPECT_EQ(resumed.frameCount(), 3u);
  ASSERT_TRUE(resumed.addFrame(twoParticles(2500).view()).ok());
  std::string text;
  ASSERT_TRUE(readWholeFile(resumed.pvdPath(), text).ok());
  EXPECT_NE(text.find("particles_0000002500.vtu"), std::string::npos);
  EXPECT_EQ(text.find("particles_0000003000.vtu"), std::string::npos);
  PvdCollection none(freshDir("none"));
  EXPECT_TRUE(none.resumeFrom(5).ok()) << "no collection yet is fine";
}

TEST(VtkWriter, MissingDirectoryIsAnIoError) {
  PvdCollection pvd("/nonexistent/vtk");
  IoStatus s = pvd.addFrame(twoParticles(0).view());
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/nonexistent/vtk/particles_0000000000.vtu"), std::string::npos) << s.message();
}
