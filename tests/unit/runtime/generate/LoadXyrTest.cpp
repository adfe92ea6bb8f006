// Tests of runtime/generate/LoadXyr: the file rules, scale and window, and every error with
// its file:line:col.
#include "generate/LoadXyr.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace vbox;

namespace {

LoadResult parse(const std::string& text, const LoadRequest& req = {}) {
  return parseXyr(text, "in.dat", req);
}

/// The single error of a one-error parse, as `location: message`.
std::string onlyError(const std::string& text) {
  const LoadResult res = parse(text);
  EXPECT_EQ(res.errors.size(), 1u) << text;
  EXPECT_TRUE(res.particles.x.empty());
  if (res.errors.empty())
    return "";
  return res.errors[0].location + ": " + res.errors[0].message;
}

} // namespace

TEST(LoadXyr, ReadsFieldsGroupsCommentsAndLineEnds) {
  const LoadResult res = parse("# header comment\n"
                               "1.5 -2 0.25\n"
                               "\n"
                               "  +3e2\t4.0e-1 , 5   Sed   ! trailing comment\r\n"
                               "; whole-line comment\n"
                               "6,7,8,sed\n"
                               "9 10 11 other");
  ASSERT_TRUE(res.errors.empty()) << res.errors[0].message;
  const XyrParticles& p = res.particles;
  ASSERT_EQ(p.x.size(), 4u);
  EXPECT_EQ(p.x, (std::vector<double>{1.5, 300.0, 6.0, 9.0}));
  EXPECT_EQ(p.y, (std::vector<double>{-2.0, 0.4, 7.0, 10.0}));
  EXPECT_EQ(p.r, (std::vector<double>{0.25, 5.0, 8.0, 11.0}));
  EXPECT_EQ(p.group, (std::vector<std::int32_t>{kNoGroup, 0, 0, 1}));
  EXPECT_EQ(p.groupNames, (std::vector<std::string>{"Sed", "other"}));
}

TEST(LoadXyr, AcceptsAByteOrderMark) {
  const LoadResult res = parse("\xEF\xBB\xBF" "1 2 3\r\n4 5 6\r\n");
  ASSERT_TRUE(res.errors.empty());
  EXPECT_EQ(res.particles.x, (std::vector<double>{1.0, 4.0}));
  // Anywhere else those bytes are not a number.
  EXPECT_EQ(onlyError("1 2 3\n\xEF\xBB\xBF" "4 5 6\n"),
            "in.dat:2:1: x value '\xEF\xBB\xBF" "4' is not a number");
}

TEST(LoadXyr, ScaleThenHalfOpenWindow) {
  // LOAD xyr.dat scale 0.1: x = scale*x, y = scale*y, r = scale*r.
  LoadRequest scaled;
  scaled.scale = 0.1;
  const LoadResult s = parse("1000 2000 60\n", scaled);
  ASSERT_EQ(s.particles.x.size(), 1u);
  EXPECT_EQ(s.particles.x[0], 1000 * 0.1);
  EXPECT_EQ(s.particles.r[0], 60 * 0.1);

  // LOAD xyr.dat x 1000.0 2000.0 y 2000.0 4000.0
  LoadRequest window;
  window.x = Interval{1000.0, 2000.0};
  window.y = Interval{2000.0, 4000.0};
  const LoadResult w = parse("1000 2000 1\n"  // on the lower edges: in
                             "2000 3000 1\n"  // on the upper x edge: out
                             "1500 3999 1\n"  // in
                             "1500 4000 1\n"  // out
                             "999 3000 1\n",  // out
                             window);
  ASSERT_TRUE(w.errors.empty());
  EXPECT_EQ(w.particles.x, (std::vector<double>{1000.0, 1500.0}));
  EXPECT_EQ(w.outsideWindow, 3u);
}

TEST(LoadXyr, EveryErrorHasFileLineAndColumn) {
  EXPECT_EQ(onlyError("1 2 3\n4 abc 6\n"), "in.dat:2:3: y value 'abc' is not a number");
  EXPECT_EQ(onlyError("1.0abc 2 3\n"), "in.dat:1:1: x value '1.0abc' is not a number");
  EXPECT_EQ(onlyError("1 2 1e999\n"), "in.dat:1:5: r value '1e999' is out of the range of a double");
  EXPECT_EQ(onlyError("nan 2 3\n"), "in.dat:1:1: x value 'nan' is not a finite number");
  EXPECT_EQ(onlyError("1 -inf 3\n"), "in.dat:1:3: y value '-inf' is not a finite number");
  EXPECT_EQ(onlyError("1 2 -3\n"), "in.dat:1:5: radius -3 must be positive");
  EXPECT_EQ(onlyError("1 2 0\n"), "in.dat:1:5: radius 0 must be positive");
  EXPECT_EQ(onlyError("\n\n 1 2\n"), "in.dat:3:5: expected 'x y r [group]' but the line has only 2 fields");
  EXPECT_EQ(onlyError("7\n"), "in.dat:1:2: expected 'x y r [group]' but the line has only 1 field");
  EXPECT_EQ(onlyError("1 2 3 g extra\n"), "in.dat:1:9: unexpected field 'extra': a line holds 'x y r [group]'");
  EXPECT_EQ(onlyError("1 2 3 gr\xc3\xa9s\n"), "in.dat:1:7: group name 'gr\xc3\xa9s' has a control or non-ASCII character");
  EXPECT_EQ(onlyError("1 2 3 a\x01" "b\n"), "in.dat:1:7: group name 'a\x01" "b' has a control or non-ASCII character");
}

TEST(LoadXyr, AllErrorsOfALineAndOfTheFileAreReported) {
  const LoadResult two = parse("x y 3\n1 2 3\n");
  ASSERT_EQ(two.errors.size(), 2u);
  EXPECT_EQ(two.errors[0].location, "in.dat:1:1");
  EXPECT_EQ(two.errors[1].location, "in.dat:1:3");
  EXPECT_TRUE(two.particles.x.empty()); // nothing is created when the file has errors

  std::string bad;
  for (int i = 0; i < 30; ++i)
    bad += "1 2 -1\n";
  const LoadResult many = parse(bad);
  ASSERT_EQ(many.errors.size(), kMaxLoadErrors + 1);
  EXPECT_EQ(many.errors.back().message, "too many errors in this file; stopped reading");
  EXPECT_EQ(many.errors.back().location, "in.dat:20");
}

TEST(LoadXyr, ScaleThatOverflowsIsAnError) {
  LoadRequest req;
  req.scale = 1e300;
  const LoadResult res = parse("1e10 2 3\n", req);
  ASSERT_EQ(res.errors.size(), 1u);
  EXPECT_EQ(res.errors[0].location, "in.dat:1:1");
  EXPECT_EQ(res.errors[0].message,
            "scaled by 1e+300 the particle (inf 2e+300 3e+300) is not finite with a positive radius");
}

TEST(LoadXyr, ValidateRequest) {
  LoadRequest req;
  EXPECT_FALSE(validateLoad(req));
  req.scale = 0.0;
  EXPECT_EQ(validateLoad(req)->message, "LOAD scale 0 must be a positive finite number");
  req.scale = 1.0;
  req.x = Interval{2000.0, 1000.0};
  EXPECT_TRUE(validateLoad(req));
}

TEST(LoadXyr, ReadsAFileAndReportsAMissingOne) {
  const std::string path = std::string(VBOX_TEST_DATA_DIR) + "/init_xyr_small.dat";
  const LoadResult res = loadXyr(path, {});
  ASSERT_TRUE(res.errors.empty()) << res.errors[0].location << ": " << res.errors[0].message;
  EXPECT_EQ(res.particles.x, (std::vector<double>{1000.5, 1100.0, 1200.0}));
  EXPECT_EQ(res.particles.y, (std::vector<double>{20.25, 20.0, 20.0}));
  EXPECT_EQ(res.particles.group, (std::vector<std::int32_t>{0, 0, 1}));
  EXPECT_EQ(res.particles.groupNames, (std::vector<std::string>{"ball_rand", "sed"}));

  const LoadResult missing = loadXyr("/nonexistent/dir/init_xyr.dat", {});
  EXPECT_TRUE(missing.ioFailure);
  ASSERT_EQ(missing.errors.size(), 1u);
  EXPECT_NE(missing.errors[0].message.find("/nonexistent/dir/init_xyr.dat"), std::string::npos);
}
