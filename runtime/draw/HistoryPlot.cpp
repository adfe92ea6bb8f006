// PLOT of two histories (HistoryPlot.h): cairo image surface, PNG.
#include "draw/HistoryPlot.h"

#include "draw/CairoSupport.h"
#include "io/AtomicFile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vbox::draw {

namespace {

constexpr int kWidth = 960, kHeight = 640;               // px
constexpr double kLeft = 110, kRight = 40, kTop = 60, kBottom = 80; // px around the plot area
constexpr double kFontSize = 15;

/// An axis: its range widened to round ticks around [lo, hi].
struct Axis {
  double lo, hi, step;
  double map(double v, double from, double to) const { return from + (v - lo) / (hi - lo) * (to - from); }
};

Axis axisAround(double lo, double hi) {
  if (!(hi > lo)) { // one value (or none): a unit-wide window around it
    const double half = lo != 0.0 ? 0.5 * std::fabs(lo) : 0.5;
    lo -= half;
    hi += half;
  }
  const double step = niceLength((hi - lo) / 5.0);
  // A value a rounding error past a tick (100.00000000001 for 100) does not add a tick.
  return Axis{std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step, step};
}

std::string tickLabel(double v, double step) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", std::fabs(v) < 1e-9 * step ? 0.0 : v);
  return buf;
}

void paint(cairo_t *cr, const io::History &y, const io::History &x,
           const std::vector<std::pair<double, double>> &points) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  double xlo = 0, xhi = 0, ylo = 0, yhi = 0;
  if (!points.empty()) {
    xlo = xhi = points[0].first;
    ylo = yhi = points[0].second;
    for (const auto &[px, py] : points) {
      xlo = std::min(xlo, px), xhi = std::max(xhi, px);
      ylo = std::min(ylo, py), yhi = std::max(yhi, py);
    }
  }
  const Axis ax = axisAround(xlo, xhi), ay = axisAround(ylo, yhi);
  const double left = kLeft, right = kWidth - kRight, top = kTop, bottom = kHeight - kBottom;
  auto px = [&](double v) { return ax.map(v, left, right); };
  auto py = [&](double v) { return ay.map(v, bottom, top); };

  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, kFontSize);
  cairo_set_line_width(cr, 1.0);
  cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
  for (double v : ticks(ax.lo, ax.hi, ax.step)) {
    cairo_move_to(cr, px(v), top);
    cairo_line_to(cr, px(v), bottom);
  }
  for (double v : ticks(ay.lo, ay.hi, ay.step)) {
    cairo_move_to(cr, left, py(v));
    cairo_line_to(cr, right, py(v));
  }
  cairo_stroke(cr);

  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_stroke(cr);
  for (double v : ticks(ax.lo, ax.hi, ax.step))
    showText(cr, px(v), bottom + 8, tickLabel(v, ax.step), 0.5, 0.0);
  for (double v : ticks(ay.lo, ay.hi, ay.step))
    showText(cr, left - 8, py(v), tickLabel(v, ay.step), 1.0, 0.5);
  showText(cr, (left + right) / 2, kHeight - 22, x.label(), 0.5, 1.0);
  cairo_save(cr);
  cairo_translate(cr, 24, (top + bottom) / 2);
  cairo_rotate(cr, -M_PI / 2);
  showText(cr, 0, 0, y.label(), 0.5, 0.5);
  cairo_restore(cr);
  showText(cr, left, top - 18,
           "HIST " + std::to_string(y.id) + " against HIST " + std::to_string(x.id) + ", " +
               std::to_string(points.size()) + " records",
           0.0, 1.0);

  if (points.empty()) {
    showText(cr, (left + right) / 2, (top + bottom) / 2, "no step recorded by both histories", 0.5, 0.5);
    return;
  }
  cairo_save(cr);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_clip(cr);
  cairo_set_source_rgb(cr, 0.10, 0.35, 0.75);
  cairo_set_line_width(cr, 2.0);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_move_to(cr, px(points[0].first), py(points[0].second));
  for (const auto &[vx, vy] : points)
    cairo_line_to(cr, px(vx), py(vy));
  cairo_stroke(cr);
  if (points.size() <= 60)
    for (const auto &[vx, vy] : points) {
      cairo_arc(cr, px(vx), py(vy), 3.0, 0, 2 * M_PI);
      cairo_fill(cr);
    }
  cairo_restore(cr);
}

} // namespace

std::vector<std::pair<double, double>> historyPoints(const io::History &y, const io::History &x) {
  std::vector<std::pair<double, double>> points;
  std::size_t i = 0, j = 0;
  while (i < x.rows.size() && j < y.rows.size()) {
    if (x.rows[i].first < y.rows[j].first)
      ++i;
    else if (y.rows[j].first < x.rows[i].first)
      ++j;
    else
      points.emplace_back(x.rows[i++].second, y.rows[j++].second);
  }
  return points;
}

std::string historyPlotFileName(const std::string &dir, int yId, int xId) {
  return dir + "/plot_" + std::to_string(yId) + "_" + std::to_string(xId) + ".png";
}

io::IoStatus renderHistoryPlot(const io::History &y, const io::History &x, std::string &png,
                               const std::string &path) {
  cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, kWidth, kHeight);
  cairo_t *cr = cairo_create(s);
  paint(cr, y, x, historyPoints(y, x));
  cairo_destroy(cr);
  cairo_surface_flush(s);
  png.clear();
  const cairo_status_t status = cairo_surface_write_to_png_stream(s, appendToString, &png);
  cairo_surface_destroy(s);
  if (status != CAIRO_STATUS_SUCCESS)
    return io::IoStatus::failure(path, std::string("drawing failed: ") + cairo_status_to_string(status));
  return io::IoStatus::success();
}

io::IoStatus drawHistoryPlot(const io::History &y, const io::History &x, const std::string &path) {
  std::string png;
  if (io::IoStatus s = renderHistoryPlot(y, x, png, path); !s.ok())
    return s;
  return io::writeFileAtomically(path, png);
}

} // namespace vbox::draw
