// Tests of runtime/generate/ExportXyr: exact text, the GROUP field, atomic write, and the
// LOAD -> EXP -> LOAD round trip bit for bit.
#include "generate/ExportXyr.h"
#include "generate/LoadXyr.h"
#include "generate/Random.h"
#include "select/Selector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <numeric>
#include <string>
#include <vector>

using namespace vbox;

namespace {

std::vector<std::size_t> all(std::size_t n) {
  std::vector<std::size_t> v(n);
  std::iota(v.begin(), v.end(), 0);
  return v;
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

} // namespace

TEST(ExportXyr, ShortestExactTextAndGroupField) {
  const std::vector<double> x{0.1, 12000.0, -1e-300}, y{1.0 / 3.0, 4500.0, 2.5}, r{60.0, 80.0, 5e-324};
  const std::vector<std::int32_t> g{1, kNoGroup, 0};
  const std::vector<std::string> names{"ball_rand", "sed"};
  const XyrView view{x, y, r, g, names};
  EXPECT_EQ(formatXyr(view, all(3), false),
            "0.1 0.3333333333333333 60\n12000 4500 80\n-1e-300 2.5 5e-324\n");
  EXPECT_EQ(formatXyr(view, all(3), true),
            "0.1 0.3333333333333333 60 sed\n12000 4500 80\n-1e-300 2.5 5e-324 ball_rand\n");
  const std::vector<std::size_t> some{2, 0};
  EXPECT_EQ(formatXyr(view, some, false), "-1e-300 2.5 5e-324\n0.1 0.3333333333333333 60\n");
}

TEST(ExportXyr, LoadExpLoadRoundTripIsBitExact) {
  // Doubles with all 53 bits random, over many magnitudes, plus awkward values.
  Random random(77);
  std::vector<double> x, y, r;
  std::vector<std::int32_t> g;
  for (int i = 0; i < 20000; ++i) {
    const double scale = std::ldexp(1.0, static_cast<int>(random.below(200)) - 100);
    x.push_back((random.uniform() - 0.5) * scale);
    y.push_back(random.uniform() * 1e4 + random.uniform() * 1e-9);
    r.push_back(60.0 + random.uniform() * 20.0);
    g.push_back(static_cast<std::int32_t>(random.below(3)) - 1);
  }
  x.push_back(0.1 + 0.2);
  y.push_back(-0.0);
  r.push_back(std::nextafter(80.0, 0.0));
  g.push_back(0);
  x.push_back(1.7976931348623157e308);
  y.push_back(2.2250738585072014e-308);
  r.push_back(4.9406564584124654e-324);
  g.push_back(1);
  const std::vector<std::string> names{"ball_rand", "sed"};
  const XyrView view{x, y, r, g, names};

  const auto dir = std::filesystem::temp_directory_path() / "vbox_exportxyr_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "init_xyr.dat").string();
  ASSERT_TRUE(exportXyr(path, view, all(x.size()), true).ok());
  const LoadResult first = loadXyr(path, {});
  ASSERT_TRUE(first.errors.empty()) << first.errors[0].location << ": " << first.errors[0].message;
  EXPECT_TRUE(sameBits(first.particles.x, x));
  EXPECT_TRUE(sameBits(first.particles.y, y));
  EXPECT_TRUE(sameBits(first.particles.r, r));
  // Group indices may be renumbered in first-seen order; the names per particle must match.
  for (std::size_t i = 0; i < g.size(); ++i) {
    const std::int32_t h = first.particles.group[i];
    ASSERT_EQ(h == kNoGroup, g[i] == kNoGroup);
    if (h != kNoGroup)
      ASSERT_EQ(first.particles.groupNames[h], names[g[i]]);
  }

  // EXP of what LOAD gave, then LOAD again: the same file, the same doubles.
  const XyrParticles& p = first.particles;
  const XyrView again{p.x, p.y, p.r, p.group, p.groupNames};
  const std::string path2 = (dir / "again.dat").string();
  ASSERT_TRUE(exportXyr(path2, again, all(p.x.size()), true).ok());
  const LoadResult second = loadXyr(path2, {});
  EXPECT_TRUE(sameBits(second.particles.x, x));
  EXPECT_TRUE(sameBits(second.particles.y, y));
  EXPECT_TRUE(sameBits(second.particles.r, r));
  EXPECT_EQ(formatXyr(again, all(p.x.size()), true), formatXyr(view, all(x.size()), true));
  std::filesystem::remove_all(dir);
}

TEST(ExportXyr, ExpOfARangeAndAFailedWrite) {
  // exp xyr.dat GROUP range y 1000.0 2000.0
  const std::vector<double> x{1, 2, 3}, y{999.0, 1000.0, 2000.0}, r{1, 1, 1};
  const std::vector<std::int32_t> g{0, 0, 0};
  const std::vector<std::string> names{"bom"};
  Selector range;
  ASSERT_FALSE(range.addBox(std::nullopt, Interval{1000.0, 2000.0}));
  std::vector<std::size_t> picked;
  range.select(x, y, g, picked);
  EXPECT_EQ(formatXyr(XyrView{x, y, r, g, names}, picked, true), "2 1000 1 bom\n");

  const io::IoStatus status =
      exportXyr("/nonexistent/dir/out.dat", XyrView{x, y, r, g, names}, picked, false);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("/nonexistent/dir/out.dat"), std::string::npos);
}
