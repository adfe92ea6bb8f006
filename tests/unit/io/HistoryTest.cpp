// Tests of runtime/io/History (HIST) and runtime/draw/HistoryPlot (PLOT): a floor carries the
// weight of the pile resting on it, a moving wall's displacement is v t, the CSV rows, the
// record steps, and the plot's points and picture.
#include "draw/HistoryPlot.h"
#include "io/History.h"
#include "../runtime/TestScenes.h"

#include <gtest/gtest.h>

#include <cairo.h>

#include <cmath>
#include <cstring>

using namespace vbox;

namespace {

/// A row of discs resting on a frictionless floor (wall 0) between two side walls, settled.
World settledRow() {
  World w;
  w.setDefaultMaterial(test::linear(2500, 1e9, 5e8, 0.3, 0.5));
  EXPECT_EQ(w.setBox(0, 0, 1000, 1000), Status::Ok);
  EXPECT_EQ(w.createWall(0, 0, 10, 1000, 10, 1e9, 5e8, 0.0), Status::Ok);
  EXPECT_EQ(w.createWall(1, 10, 1000, 10, 10, 1e9, 5e8, 0.0), Status::Ok);
  for (int k = 0; k < 8; ++k)
    EXPECT_EQ(w.addParticle(100 + 100 * k, 70 + 5 * k, 50, -1, nullptr), Status::Ok);
  EXPECT_EQ(w.setTimeStep(1e-2), Status::Ok);
  EXPECT_EQ(w.setGravity(0, -9.8), Status::Ok);
  EXPECT_EQ(w.cycle(5000), Status::Ok) << w.lastError();
  return w;
}

double weight(const World &w) {
  double sum = 0;
  for (double m : w.particles().mass)
    sum += m * 9.8;
  return sum;
}

} // namespace

TEST(History, TheFloorCarriesTheWeight) {
  World w = settledRow();
  const std::array<double, 2> f = io::wallForce(w, w.walls().find(0));
  EXPECT_NEAR(-f[1] / weight(w), 1.0, 1e-9);
  EXPECT_NEAR(f[0] / weight(w), 0.0, 1e-9) << "a frictionless floor takes no shear";
  EXPECT_EQ(io::wallForce(w, w.walls().find(1))[1], 0.0) << "the side wall touches nothing";
}

TEST(History, NothingBeforeTheFirstStep) {
  World w;
  EXPECT_EQ(w.createWall(0, 0, 0, 10, 0, 1e9, 1e9, 0), Status::Ok);
  EXPECT_EQ(io::wallForce(w, 0), (std::array<double, 2>{0.0, 0.0}));
}

TEST(History, RecordsAtMultiplesOfTheInterval) {
  World w = settledRow();
  ASSERT_EQ(w.step(), 5000u);
  io::HistoryRecorder r;
  ASSERT_EQ(r.add(w, 1, 100, io::HistoryQuantity::WallYForce, 0), "");
  ASSERT_EQ(r.add(w, 2, 30, io::HistoryQuantity::WallXDisp, 1), "");
  ASSERT_EQ(r.add(w, 3, 7, io::HistoryQuantity::Step, 0), "");
  EXPECT_EQ(r.find(1)->rows.size(), 1u) << "5000 is a multiple of 100: recorded at once";
  EXPECT_TRUE(r.find(2)->rows.empty());
  EXPECT_EQ(r.stepsToNextRecord(5000), 5u); // 5005 = 7 x 715 comes before 5010 = 30 x 167
  EXPECT_EQ(r.add(w, 4, 10, io::HistoryQuantity::WallXForce, 9), "HIST 4: there is no wall with ID 9");
  EXPECT_EQ(r.add(w, 1, 10, io::HistoryQuantity::Kinetic, 0), "HIST 1 is defined twice");
  EXPECT_EQ(r.add(w, 5, 0, io::HistoryQuantity::Kinetic, 0), "HIST 5: the interval must be at least one step");

  ASSERT_EQ(w.setWallVelocity(1, 2.0, 0.0), Status::Ok);
  for (int k = 0; k < 60; ++k) {
    ASSERT_EQ(w.cycle(5), Status::Ok);
    r.record(w);
    r.record(w); // a second call at the same step adds nothing
  }
  const io::History &disp = *r.find(2);
  ASSERT_EQ(disp.rows.size(), 10u); // 5010 ... 5280
  for (const auto &[step, x] : disp.rows)
    EXPECT_NEAR(x, 2.0 * 1e-2 * static_cast<double>(step - 5000), 1e-12);
  EXPECT_EQ(r.find(3)->rows.front().first, 5005u);
  EXPECT_EQ(io::historyCsv(disp).substr(0, 32), "step,wall_1_xdisp\n5010,0.1999999");
  EXPECT_EQ(disp.label(), "wall 1 x displacement (m)");
  EXPECT_EQ(r.find(3)->columnName(), "step");
  EXPECT_EQ(io::historyFileName("data", 7), "data/hist_7.csv");
}

TEST(HistoryPlot, PointsAreTheCommonSteps) {
  io::History y{1, 2, io::HistoryQuantity::Kinetic, 0, {{0, 1.0}, {2, 2.0}, {4, 3.0}, {6, 4.0}}};
  io::History x{2, 3, io::HistoryQuantity::Time, 0, {{0, 0.0}, {3, 0.3}, {6, 0.6}}};
  const auto points = draw::historyPoints(y, x);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0], (std::pair<double, double>{0.0, 1.0}));
  EXPECT_EQ(points[1], (std::pair<double, double>{0.6, 4.0}));
  EXPECT_EQ(draw::historyPlotFileName("out", 4, 3), "out/plot_4_3.png");
}

namespace {

struct PngReader {
  const std::string &bytes;
  std::size_t pos = 0;
  static cairo_status_t read(void *closure, unsigned char *data, unsigned int length) {
    auto *r = static_cast<PngReader *>(closure);
    if (r->bytes.size() - r->pos < length)
      return CAIRO_STATUS_READ_ERROR;
    std::memcpy(data, r->bytes.data() + r->pos, length);
    r->pos += length;
    return CAIRO_STATUS_SUCCESS;
  }
};

/// Pixels of the curve's blue in a PNG.
int bluePixels(const std::string &png, int &width, int &height) {
  PngReader reader{png};
  cairo_surface_t *s = cairo_image_surface_create_from_png_stream(&PngReader::read, &reader);
  width = cairo_image_surface_get_width(s);
  height = cairo_image_surface_get_height(s);
  const unsigned char *data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  int blue = 0;
  for (int yy = 0; yy < height; ++yy)
    for (int xx = 0; xx < width; ++xx) {
      std::uint32_t p;
      std::memcpy(&p, data + static_cast<std::size_t>(yy) * stride + 4 * xx, 4);
      const int r = (p >> 16) & 255, g = (p >> 8) & 255, b = p & 255;
      blue += b > 150 && r < 80 && g < 130;
    }
  cairo_surface_destroy(s);
  return blue;
}

} // namespace

TEST(HistoryPlot, DrawsTheCurveReproducibly) {
  io::History y{1, 1, io::HistoryQuantity::WallXForce, 1, {}};
  io::History x{2, 1, io::HistoryQuantity::WallXDisp, 1, {}};
  for (std::uint64_t s = 0; s <= 100; ++s) {
    y.rows.emplace_back(s, -1e9 * std::sin(0.05 * static_cast<double>(s)));
    x.rows.emplace_back(s, 0.5 * static_cast<double>(s));
  }
  std::string png, again;
  ASSERT_TRUE(draw::renderHistoryPlot(y, x, png, "plot.png").ok());
  ASSERT_TRUE(draw::renderHistoryPlot(y, x, again, "plot.png").ok());
  EXPECT_EQ(png, again);
  int width = 0, height = 0;
  EXPECT_GT(bluePixels(png, width, height), 500);
  EXPECT_EQ(width, 960);
  EXPECT_EQ(height, 640);

  io::History none{3, 1, io::HistoryQuantity::Step, 0, {}};
  ASSERT_TRUE(draw::renderHistoryPlot(none, x, png, "plot.png").ok());
  EXPECT_EQ(bluePixels(png, width, height), 0) << "no common steps: axes and a note only";
}
