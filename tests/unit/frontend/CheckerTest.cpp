//===- CheckerTest.cpp - facts and errors of the checker (LANGUAGE.md §9) --===//
#include "Checker.h"
#include "Parser.h"
#include "io/SavFormat.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace vbox;

namespace {
struct Checked {
  SourceManager sm;
  DiagnosticsEngine diags;
  CheckedProgram result;
  explicit Checked(std::string text, std::string base = "") {
    FileId f = sm.addBuffer("t.py", std::move(text));
    CheckOptions o;
    o.baseDirectory = base;
    result = checkProgram(parseBuffer(sm, f, diags), sm, diags, o);
  }
  bool has(diag::DiagId id) const {
    for (const Diagnostic &d : diags.diagnostics())
      if (d.id == id) return true;
    return false;
  }
};

const char *kPush = "START\nSET disk %s\n"
                    "BOX left 0.0 right 41000.0 bottom 0.0 height 11000.0 kn=0e10 ks=0e10 fric 0.00\n"
                    "WALL ID 1, NODES ( 10.0 , 10000.0 ) ( 10.0 , 10.0 ), kn=0e10 ks=0e10 fric 0.0\n"
                    "GEN NUM 100000 rad discrete 60.0 80.0, x ( 10.0, 40000.0 ), y ( 10.0, 10000.0 ) GROUP g\n"
                    "PROP density 2.5e3, fric 0.0, shear 2.9e9, poiss 0.2, damp 0.4, hertz range group g\n"
                    "SET DT %s, GRAVITY 0.0, -9.8\nCYC 5000\nWALL ID 1 XV 2.0\nIMPLE WALL ID 1 XMOVE 100\nSTOP\n";

std::string push(const char *disk, const char *dt) {
  char buf[1024];
  std::snprintf(buf, sizeof buf, kPush, disk, dt);
  return buf;
}
} // namespace

TEST(Checker, ManualPushSceneWithSpheresIsStable) {
  Checked c(push("off", "5e-2"));
  EXPECT_TRUE(c.result.ok);
  ASSERT_EQ(c.result.facts.phases.size(), 2u);
  EXPECT_EQ(c.result.facts.phases[0].verdict, stability::Verdict::Stable);
  EXPECT_DOUBLE_EQ(*c.result.facts.phases[0].dt, 0.05);
  EXPECT_FALSE(c.result.facts.phases[0].diskMasses);
  EXPECT_TRUE(c.result.facts.walls.at(1).moves);
  EXPECT_TRUE(c.result.facts.endsWithStop);
}

TEST(Checker, DiscMassesAtManualStepAreRefused) {
  Checked c(push("on", "5e-2"));
  EXPECT_FALSE(c.result.ok);
  EXPECT_TRUE(c.has(diag::err_time_step_unstable));
  EXPECT_EQ(c.result.facts.phases[0].verdict, stability::Verdict::Refused);
}

TEST(Checker, HundredTimesTheStepIsRefused) {
  Checked c(push("off", "5.0"));
  EXPECT_TRUE(c.has(diag::err_time_step_unstable));
}

TEST(Checker, AllErrorsInOnePass) {
  Checked c("START\nWALL ID 3 XV 1\nPROP COLOR red RANGE GROUP nobody\nCYC 10\nSTOP\n");
  EXPECT_TRUE(c.has(diag::err_wall_not_created));
  EXPECT_TRUE(c.has(diag::err_group_not_assigned));
  EXPECT_TRUE(c.has(diag::err_dt_not_set));
  EXPECT_EQ(c.diags.errorCount(), 3u);
}

TEST(Checker, RestoreMakesWallsAndGroupsUnknownNotMissing) {
  std::string dir = ::testing::TempDir();
  io::Checkpoint empty; // a checkpoint of a world without particles
  empty.tables.emplace_back("particles", 0);
  std::ofstream(dir + "/r.sav", std::ios::binary) << io::encodeCheckpoint(empty);
  Checked c("RES r.sav\nWALL id 1 xv 2.0\nPROP COLOR red RANGE GROUP sed\nIMPLE wall id 1 xmove 10\nSTOP\n", dir);
  EXPECT_TRUE(c.result.ok) << c.diags.errorCount();
  EXPECT_TRUE(c.result.facts.restoredState);
  ASSERT_EQ(c.result.facts.restores.size(), 1u);
  EXPECT_EQ(c.result.facts.walls.at(1).created, nullptr);
}

TEST(Checker, LoadFileParticlesAndGroups) {
  std::string dir = ::testing::TempDir();
  std::ofstream(dir + "/p.dat") << "0 0 1 base\n10 0 2\n";
  Checked c("LOAD p.dat SCALE 2\nPROP COLOR red RANGE GROUP base\nSTOP\n", dir);
  EXPECT_TRUE(c.result.ok);
  ASSERT_EQ(c.result.facts.loads.size(), 1u);
  ASSERT_EQ(c.result.facts.loads[0].particles.r.size(), 2u);
  EXPECT_DOUBLE_EQ(c.result.facts.loads[0].particles.r[1], 4.0);
  EXPECT_EQ(c.result.facts.groups, std::vector<std::string>{"base"});
}

TEST(Checker, ImpleOnAWallAtRest) {
  Checked c("START\nWALL ID 1 NODES (0 0) (0 10)\nSET DT 1\nIMPLE WALL ID 1 XMOVE 10\nSTOP\n");
  EXPECT_TRUE(c.has(diag::err_imple_wall_at_rest));
}

TEST(Diagnostics, NumbersInMessagesAreReadable) {
  const double noisy = std::nextafter(1.2e-7, 1.0); // 1.2000000000000002e-07, as arithmetic makes it
  EXPECT_EQ(formatNumber(noisy), "1.2000000000000002e-07"); // exact where round trips matter
  EXPECT_EQ(formatNumber(noisy, kReadableDigits), "1.2e-07");
  EXPECT_EQ(formatNumber(0.1 + 0.2, kReadableDigits), "0.3");
  EXPECT_EQ(formatNumber(4000.0, kReadableDigits), "4000.0");
  EXPECT_EQ(formatNumber(0.05, kReadableDigits), "0.05");
  EXPECT_EQ(formatNumber(123456789.125, kReadableDigits), "123456789.125");
}
