// Tests of runtime/draw: strata colours land in their bands, the formats are what they claim,
// same frame gives same bytes, colormap files and the top surface.
#include "draw/FrameDrawing.h"
#include "draw/TopSurface.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace vbox;
using namespace vbox::draw;

namespace {

/// A 10 km x 1.5 km box of 50 m particles in three 500 m strata: lg, green, yellow (colours 0, 1, 2),
/// with a floor wall and a pushing wall on the left.
io::FrameData layeredScene() {
  io::FrameData f;
  f.step = 46000;
  f.time = 2300;
  std::uint64_t id = 0;
  const double r = 50;
  for (int row = 0; row * 2 * r < 1500; ++row) {
    double y = r + row * 2 * r;
    for (int col = 0; (col + 1) * 2 * r <= 10000; ++col) {
      double x = r + col * 2 * r + (row % 2 ? 0.5 * r : 0.0);
      f.addParticle(id++, x, y, r, static_cast<std::uint8_t>(y / 500.0));
    }
  }
  f.walls.push_back(io::WallSegment{0, 0, 0, 10000, 0, 0, 0, 5});
  f.walls.push_back(io::WallSegment{1, -200, 2000, -200, 0, 2, 0, 7});
  return f;
}

struct Pixel {
  int r, g, b;
};

Pixel pixelAt(const RasterImage &img, const PlotLayout &L, double x, double y) {
  int px = static_cast<int>(L.pageX(x) * img.pixelsPerPoint), py = static_cast<int>(L.pageY(y) * img.pixelsPerPoint);
  const std::uint8_t *p = &img.rgb[(static_cast<size_t>(py) * img.width + px) * 3];
  return {p[0], p[1], p[2]};
}

/// The share of pixels in a world rectangle that have colour c (±8 per channel).
double shareOf(const RasterImage &img, const PlotLayout &L, double x0, double x1, double y0, double y1, Rgb c) {
  int hits = 0, all = 0;
  for (double y = y0; y < y1; y += 10)
    for (double x = x0; x < x1; x += 10) {
      Pixel p = pixelAt(img, L, x, y);
      ++all;
      if (std::abs(p.r - c.r * 255) <= 8 && std::abs(p.g - c.g * 255) <= 8 && std::abs(p.b - c.b * 255) <= 8)
        ++hits;
    }
  return static_cast<double>(hits) / all;
}

} // namespace

TEST(FrameDrawing, StrataColoursAppearInTheirBands) {
  io::FrameData f = layeredScene();
  PlotOptions o;
  o.xmax = 10000;
  o.ymax = 2000;
  o.dpi = 300;
  o.majorLocator = 2000;
  o.minorLocator = 500;
  RasterImage img = renderRaster(f.view(), o);
  PlotLayout L = layoutPlot(f.view(), o);
  ASSERT_GT(img.width, 1000);
  EXPECT_EQ(img.width, static_cast<int>(std::ceil(14 / 2.54 * 300)));
  ColourTable t = defaultColourTable();
  // Packed discs cover ~80 % of a band; each band must be mostly its own colour and not the others'.
  EXPECT_GT(shareOf(img, L, 1000, 9000, 100, 400, t[0]), 0.6);
  EXPECT_GT(shareOf(img, L, 1000, 9000, 600, 900, t[1]), 0.6);
  EXPECT_GT(shareOf(img, L, 1000, 9000, 1100, 1400, t[2]), 0.6);
  EXPECT_LT(shareOf(img, L, 1000, 9000, 100, 400, t[1]), 0.01);
  EXPECT_LT(shareOf(img, L, 1000, 9000, 600, 900, t[2]), 0.01);
  // Above the pile (1.5-2 km) the page is white.
  EXPECT_GT(shareOf(img, L, 1000, 9000, 1650, 1950, Rgb{1, 1, 1}), 0.97);
  // Outside the plot, left of the y axis, no particle colour leaks.
  Pixel margin = pixelAt(img, L, -300, 1000);
  EXPECT_EQ(margin.r, 255);
  EXPECT_EQ(margin.g, 255);
  // The pushing wall (blue, colour 7) at x = -200 m is outside the window [0, 10 km] and clipped;
  // with the window widened it is drawn.
  Pixel clipped = pixelAt(img, L, -200, 1800);
  EXPECT_EQ(clipped.b, 255);
  EXPECT_EQ(clipped.r, 255);
  o.xmin = -1000;
  img = renderRaster(f.view(), o);
  L = layoutPlot(f.view(), o);
  Pixel wall = pixelAt(img, L, -200, 1800);
  EXPECT_LT(wall.r, 60);
  EXPECT_GT(wall.b, 150);
}

TEST(FrameDrawing, ColourMapReplacesTheTable) {
  io::FrameData f = layeredScene();
  PlotOptions o;
  o.dpi = 300;
  ColourTable custom;
  ASSERT_TRUE(parseColourTable("# mine\n0 0 1\n1 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n",
                               "mine.txt", custom)
                  .ok());
  o.colours = custom;
  RasterImage img = renderRaster(f.view(), o);
  PlotLayout L = layoutPlot(f.view(), o);
  EXPECT_GT(shareOf(img, L, 1000, 9000, 100, 400, Rgb{0, 0, 1}), 0.6);
  EXPECT_GT(shareOf(img, L, 1000, 9000, 600, 900, Rgb{1, 0, 0}), 0.6);
}

TEST(FrameDrawing, ColourMapErrorsNameTheLine) {
  ColourTable t;
  io::IoStatus s = parseColourTable("0 0 0\n0 0 2\n", "c.txt", t);
  EXPECT_EQ(s.message(), "'c.txt': line 2: '2' is not a number between 0 and 1");
  s = parseColourTable("0 0 0\n0 0\n", "c.txt", t);
  EXPECT_EQ(s.message(), "'c.txt': line 2: expected three numbers r g b, found 2 values");
  s = parseColourTable("0 0 0\n", "c.txt", t);
  EXPECT_EQ(s.message(), "'c.txt': has 1 colours; a colormap needs ten lines of r g b");
}

TEST(FrameDrawing, BondsAreRedInTensionBlueInCompressionBlackBroken) {
  io::FrameData f;
  f.addParticle(0, 1000, 1000, 10);
  f.addParticle(1, 9000, 1000, 10);
  f.addParticle(2, 1000, 5000, 10);
  f.addParticle(3, 9000, 5000, 10);
  f.addParticle(4, 1000, 9000, 10);
  f.addParticle(5, 9000, 9000, 10);
  f.bonds = {{0, 1, true, 5.0}, {2, 3, true, -5.0}, {4, 5, false, 0.0}};
  PlotOptions o;
  o.bondPlot = true;
  o.surfaceShow = false;
  o.xmax = 10000;
  o.ymax = 10000;
  o.dpi = 300;
  o.lineWidth = 4;
  RasterImage img = renderRaster(f.view(), o);
  PlotLayout L = layoutPlot(f.view(), o);
  Pixel tension = pixelAt(img, L, 5000, 1000), compression = pixelAt(img, L, 5000, 5000),
        broken = pixelAt(img, L, 5000, 9000);
  EXPECT_GT(tension.r, 150);
  EXPECT_LT(tension.b, 60);
  EXPECT_GT(compression.b, 150);
  EXPECT_LT(compression.r, 60);
  EXPECT_LT(broken.r + broken.g + broken.b, 100);
  o.bondPlot = false;
  Pixel off = pixelAt(renderRaster(f.view(), o), L, 5000, 1000);
  EXPECT_EQ(off.r + off.g + off.b, 3 * 255) << "no bonds without --bondplot";
}

TEST(FrameDrawing, EveryFormatHasItsSignatureAndIsReproducible) {
  io::FrameData f = layeredScene();
  PlotOptions o;
  o.dpi = 72;
  struct Case {
    ImageFormat format;
    std::string magic;
  } cases[] = {{ImageFormat::Ps, "%!PS-Adobe"},
               {ImageFormat::Pdf, "%PDF-"},
               {ImageFormat::Svg, "<?xml"},
               {ImageFormat::Png, "\x89PNG"},
               {ImageFormat::Jpeg, "\xff\xd8\xff"}};
  for (const Case &c : cases) {
    std::string a, b;
    ASSERT_TRUE(renderFrame(f.view(), o, c.format, a).ok());
    ASSERT_TRUE(renderFrame(f.view(), o, c.format, b).ok());
    EXPECT_EQ(a.substr(0, c.magic.size()), c.magic) << imageExtension(c.format);
    EXPECT_TRUE(a == b) << "same frame, same bytes: " << imageExtension(c.format);
  }
}

TEST(FrameDrawing, BadOptionsAreReported) {
  io::FrameData f = layeredScene();
  PlotOptions o;
  o.xmin = 5000;
  o.xmax = 1000;
  std::string bytes;
  io::IoStatus s = renderFrame(f.view(), o, ImageFormat::Png, bytes, "p.png");
  EXPECT_EQ(s.message(), "'p.png': --xmax must be greater than --xmin");
}

TEST(TopSurface, FollowsTheHighestParticleInEachBin) {
  io::FrameData f;
  f.addParticle(0, 10, 10, 10);
  f.addParticle(1, 30, 10, 10);
  f.addParticle(2, 30, 30, 10);
  f.addParticle(3, 90, 10, 10); // after an empty bin: a second run
  auto runs = topSurface(f.view().particles, 20);
  ASSERT_EQ(runs.size(), 2u);
  ASSERT_EQ(runs[0].size(), 2u);
  EXPECT_DOUBLE_EQ(runs[0][0].x, 10);
  EXPECT_DOUBLE_EQ(runs[0][0].y, 20);
  EXPECT_DOUBLE_EQ(runs[0][1].x, 30);
  EXPECT_DOUBLE_EQ(runs[0][1].y, 40);
  ASSERT_EQ(runs[1].size(), 1u);
  EXPECT_DOUBLE_EQ(runs[1][0].y, 20);
}
