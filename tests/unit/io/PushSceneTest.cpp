// The picture test of issue 5: a small settled and pushed push.py scene, drawn through the
// engine's state (WorldFrame) to pixels: each stratum's colour dominates its own band, in
// push.py's order, before and after the wall moved, and the wall is drawn where it stands.
#include "PushScene.h"
#include "../runtime/TestScenes.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using namespace vbox;

namespace {

/// The colour (0-9) most pixels of a world rectangle have, and its share; -1 when white wins.
std::pair<int, double> dominantColour(const draw::RasterImage &img, const draw::PlotLayout &L,
                                      const draw::ColourTable &table, double x0, double x1, double y0, double y1) {
  std::array<int, 11> count{};
  int all = 0;
  for (double y = y0; y <= y1; y += 2)
    for (double x = x0; x <= x1; x += 5) {
      int px = static_cast<int>(L.pageX(x) * img.pixelsPerPoint), py = static_cast<int>(L.pageY(y) * img.pixelsPerPoint);
      const std::uint8_t *p = &img.rgb[(static_cast<size_t>(py) * img.width + px) * 3];
      ++all;
      int match = 10; // white or an antialiased edge
      for (int c = 0; c < 10; ++c)
        if (std::abs(p[0] - table[c].r * 255) <= 6 && std::abs(p[1] - table[c].g * 255) <= 6 &&
            std::abs(p[2] - table[c].b * 255) <= 6)
          match = c;
      ++count[static_cast<size_t>(match)];
    }
  int best = 0;
  for (int c = 1; c < 10; ++c)
    if (count[static_cast<size_t>(c)] > count[static_cast<size_t>(best)])
      best = c;
  return {best, static_cast<double>(count[static_cast<size_t>(best)]) / all};
}

void expectStrataInOrder(const World &w, const test::PushSceneSize &s, double xFrom) {
  const std::pair<std::int32_t, int> wallColours[] = {{0, 5}, {1, 7}, {2, 3}};
  io::WorldFrame view(w, wallColours);
  draw::PlotOptions o;
  o.xmax = s.width;
  o.ymax = 1500;
  o.dpi = 300;
  o.surfaceShow = false;
  o.majorLocator = 1000;
  o.minorLocator = 250;
  draw::RasterImage img = draw::renderRaster(view.frame(), o);
  draw::PlotLayout L = draw::layoutPlot(view.frame(), o);
  const double band = s.keepHeight / 8;
  for (int layer = 0; layer < 8; ++layer) {
    // The middle half of the band: stratum boundaries are a particle row wide.
    auto [colour, share] = dominantColour(img, L, o.colours, xFrom, s.width - 300, layer * band + 0.3 * band,
                                          (layer + 1) * band - 0.3 * band);
    EXPECT_EQ(colour, test::kPushStrata[layer]) << "stratum " << layer;
    EXPECT_GT(share, 0.35) << "stratum " << layer;
  }
  // Above the pile: white.
  auto [aboveColour, aboveShare] = dominantColour(img, L, o.colours, xFrom, s.width - 300, 1200, 1450);
  EXPECT_EQ(aboveShare, 0.0) << "no particle colour above the pile (found " << aboveColour << ")";
  // The pushing wall (blue, colour 7) at its position, drawn over the frame.
  double wallX = w.walls().segments()[1].x1;
  int px = static_cast<int>(L.pageX(wallX) * img.pixelsPerPoint),
      py = static_cast<int>(L.pageY(1300) * img.pixelsPerPoint);
  const std::uint8_t *p = &img.rgb[(static_cast<size_t>(py) * img.width + px) * 3];
  EXPECT_LT(p[0], 40);
  EXPECT_GT(p[2], 200);
}

} // namespace

TEST(PushScene, StrataColoursAppearInTheirBandsBeforeAndAfterThePush) {
  test::PushSceneSize s;
  s.width = 5000;
  s.fillHeight = 1500;
  s.keepHeight = 1000;
  s.r1 = 25;
  s.r2 = 30;
  s.push = 200;
  s.outputEvery = 200;
  World w;
  test::runOnOneThread(w);
  io::PvdCollection noFiles("");
  ASSERT_TRUE(test::settlePushScene(w, s, noFiles));
  EXPECT_GT(w.particles().size(), 1500u);
  EXPECT_GT(w.intactBondCount(), 3000u);
  expectStrataInOrder(w, s, 300);

  ASSERT_TRUE(test::pushPushScene(w, s, noFiles));
  EXPECT_NEAR(w.walls().segments()[1].x1, 10 + 200, s.wallSpeed * w.params().dt) << "IMPLE stops within a step";
  expectStrataInOrder(w, s, 500);
}
