// Tests of the SAV container: exact round trip, and a clear error for truncated, corrupted,
// foreign and newer-version files.
#include "io/SavFormat.h"

#include "io/AtomicFile.h"
#include "io/StopSignal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <unistd.h>

using namespace vbox::io;

namespace {

Checkpoint sample() {
  Checkpoint c;
  c.features = 0x2b;
  c.step = 46000;
  c.time = 2300.0000000000005;
  c.rngState = {0x0123456789abcdefull, 42, ~0ull, 7};
  c.values = {{"dt", 0.05}, {"imple_moved", 1234.5}};
  c.groupNames = {"ball_rand", "top"};
  SavTable p("particles", 3);
  p.add("x", std::vector<double>{0.1, 1.0 / 3.0, -0.0});
  p.add("id", std::vector<std::uint64_t>{7, 9, 11});
  p.add("colour", std::vector<std::uint8_t>{0, 5, 9});
  p.add("group", std::vector<std::uint32_t>{0, 1, 1});
  c.tables.push_back(p);
  SavTable walls("walls", 1);
  walls.add("x1", std::vector<double>{10.0});
  walls.add("id", std::vector<std::int64_t>{-1});
  c.tables.push_back(walls);
  c.tables.push_back(SavTable("bonds", 0));
  return c;
}

std::string decodeError(std::string_view bytes) {
  Checkpoint c;
  IoStatus s = decodeCheckpoint(bytes, "run.sav", c);
  return s.ok() ? "ok" : s.message();
}

} // namespace

TEST(SavFormat, NameHasTenDigits) { EXPECT_EQ(savFileName("data", 46000), "data/0000046000.sav"); }

TEST(SavFormat, RoundTripIsExactAndBytesAreDeterministic) {
  Checkpoint c = sample();
  std::string dir = ::testing::TempDir() + "vbox_sav" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::string path = savFileName(dir, c.step);
  ASSERT_TRUE(writeCheckpoint(c, path).ok());
  Checkpoint d;
  IoStatus s = readCheckpoint(path, d);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(d.features, 0x2bu);
  EXPECT_EQ(d.step, 46000u);
  EXPECT_EQ(d.time, c.time);
  EXPECT_EQ(d.rngState, c.rngState);
  ASSERT_EQ(d.values.size(), 2u);
  double moved = 0;
  ASSERT_TRUE(d.value("imple_moved", moved, path).ok());
  EXPECT_EQ(moved, 1234.5);
  EXPECT_EQ(d.value("nothing", moved, path).message(), "'" + path + "': the checkpoint has no value 'nothing'");
  EXPECT_EQ(d.groupNames, c.groupNames);
  const SavTable *p = d.table("particles");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->rows(), 3u);
  std::vector<double> x;
  ASSERT_TRUE(p->get("x", x, path).ok());
  EXPECT_EQ(x[1], 1.0 / 3.0);
  EXPECT_TRUE(std::signbit(x[2])) << "-0.0 keeps its sign bit";
  std::vector<std::uint8_t> colour;
  ASSERT_TRUE(p->get("colour", colour, path).ok());
  EXPECT_EQ(colour, (std::vector<std::uint8_t>{0, 5, 9}));
  std::vector<std::int64_t> wid;
  ASSERT_TRUE(d.table("walls")->get("id", wid, path).ok());
  EXPECT_EQ(wid[0], -1);
  EXPECT_EQ(d.table("bonds")->rows(), 0u);
  EXPECT_EQ(d.table("contacts"), nullptr);
  EXPECT_EQ(encodeCheckpoint(d), encodeCheckpoint(c)) << "same state, same bytes";
}

TEST(SavFormat, ColumnMismatchIsNamed) {
  Checkpoint c;
  ASSERT_TRUE(decodeCheckpoint(encodeCheckpoint(sample()), "run.sav", c).ok());
  std::vector<std::uint64_t> wrongType;
  EXPECT_EQ(c.table("particles")->get("x", wrongType, "run.sav").message(),
            "'run.sav': column 'x' of table 'particles' holds f64, this program expects u64");
  std::vector<double> missing;
  EXPECT_EQ(c.table("particles")->get("spin", missing, "run.sav").message(),
            "'run.sav': table 'particles' has no column 'spin'");
}

TEST(SavFormat, EveryTruncationIsReportedAsTruncated) {
  std::string bytes = encodeCheckpoint(sample());
  for (size_t cut = 8; cut < bytes.size(); ++cut) {
    std::string e = decodeError(std::string_view(bytes).substr(0, cut));
    EXPECT_NE(e.find("truncated"), std::string::npos) << "cut at " << cut << ": " << e;
  }
  EXPECT_EQ(decodeError(std::string_view(bytes).substr(0, 20)),
            "'run.sav': truncated: the file ends inside its header (20 bytes)");
}

TEST(SavFormat, EveryFlippedByteIsCaught) {
  std::string bytes = encodeCheckpoint(sample());
  for (size_t at = 0; at < bytes.size(); ++at) {
    std::string bad = bytes;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    EXPECT_NE(decodeError(bad), "ok") << "flip at " << at;
  }
  std::string bad = bytes;
  bad[100] = static_cast<char>(bad[100] ^ 1);
  EXPECT_EQ(decodeError(bad), "'run.sav': corrupted: the checksum (XXH3) does not match the content");
}

TEST(SavFormat, ForeignAndNewerFilesAreRefused) {
  EXPECT_EQ(decodeError("# vboxc particle data, format 1\n"),
            "'run.sav': not a vboxc checkpoint (it does not start with the SAV magic \"VBOXSAV\"; files of the "
            "original VBOX cannot be read)");
  EXPECT_NE(decodeError("").find("not a vboxc checkpoint"), std::string::npos);
  std::string bytes = encodeCheckpoint(sample());
  bytes[8] = 3; // format version 3
  EXPECT_EQ(decodeError(bytes),
            "'run.sav': checkpoint format version 3 is newer than this program reads (version 2); use a newer vboxc");
  Checkpoint c;
  EXPECT_EQ(readCheckpoint("/nonexistent/0000000001.sav", c).message(),
            "cannot open '/nonexistent/0000000001.sav': No such file or directory");
}

TEST(StopSignal, HandlerOnlySetsTheFlag) {
  installStopHandlers();
  clearStopSignal();
  EXPECT_EQ(stopSignalReceived(), 0);
  std::raise(SIGTERM);
  EXPECT_EQ(stopSignalReceived(), SIGTERM) << "the process is still alive and knows why it must stop";
  EXPECT_STREQ(stopSignalName(stopSignalReceived()), "SIGTERM");
  clearStopSignal();
  removeStopHandlers();
  EXPECT_EQ(resumeHint(SIGINT, 12000, "data/0000012000.sav"),
            "stopped by SIGINT at step 12000; checkpoint data/0000012000.sav written.\n"
            "To continue, start a script with: RES data/0000012000.sav");
}
