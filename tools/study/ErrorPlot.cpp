// ErrorPlot: log-log axes, decade ticks, points joined per series, labels (ErrorPlot.h).
#include "ErrorPlot.h"

#include "draw/CairoSupport.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace vbox::study {

namespace {

constexpr int kWidth = 800, kHeight = 560;
constexpr double kLeft = 90, kRight = 30, kTop = 50, kBottom = 70;
constexpr double kColours[][3] = {{0.10, 0.35, 0.75}, {0.80, 0.30, 0.10}, {0.15, 0.60, 0.25}};

struct LogRange {
  double lo, hi; // decades (log10), whole numbers around the data
  double map(double value, double from, double to) const {
    return from + (std::log10(value) - lo) / (hi - lo) * (to - from);
  }
};

LogRange decades(double lo, double hi) {
  LogRange r{std::floor(std::log10(lo)), std::ceil(std::log10(hi))};
  if (r.hi <= r.lo)
    r.hi = r.lo + 1;
  return r;
}

std::string decadeLabel(double exponent) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "1e%d", static_cast<int>(exponent));
  return buf;
}

} // namespace

bool writeErrorPlot(const std::string &path, const std::string &title, const std::string &yLabel,
                    const std::vector<PlotSeries> &series, std::string &why) {
  double xMin = std::numeric_limits<double>::infinity(), xMax = 0;
  double yMin = std::numeric_limits<double>::infinity(), yMax = 0;
  for (const PlotSeries &s : series)
    for (const PlotPoint &p : s.points)
      if (p.error > 0 && p.runSeconds > 0 && std::isfinite(p.error)) {
        xMin = std::min(xMin, p.runSeconds);
        xMax = std::max(xMax, p.runSeconds);
        yMin = std::min(yMin, p.error);
        yMax = std::max(yMax, p.error);
      }
  if (!(xMax > 0)) {
    why = "no level has a positive error and run time to plot";
    return false;
  }
  const LogRange xs = decades(xMin, xMax), ys = decades(yMin, yMax);
  const double x0 = kLeft, x1 = kWidth - kRight, y0 = kHeight - kBottom, y1 = kTop;

  cairo_surface_t *surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, kWidth, kHeight);
  cairo_t *cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

  // Grid and decade ticks.
  cairo_set_font_size(cr, 13);
  cairo_set_line_width(cr, 1);
  // Minor ticks at 2..9 of each decade.
  cairo_set_source_rgb(cr, 0, 0, 0);
  for (double e = xs.lo; e < xs.hi; ++e)
    for (int m = 2; m <= 9; ++m) {
      const double x = xs.map(m * std::pow(10.0, e), x0, x1);
      cairo_move_to(cr, x, y0);
      cairo_line_to(cr, x, y0 - 5);
    }
  for (double e = ys.lo; e < ys.hi; ++e)
    for (int m = 2; m <= 9; ++m) {
      const double y = ys.map(m * std::pow(10.0, e), y0, y1);
      cairo_move_to(cr, x0, y);
      cairo_line_to(cr, x0 + 5, y);
    }
  cairo_stroke(cr);
  for (double e = xs.lo; e <= xs.hi; ++e) {
    const double x = x0 + (e - xs.lo) / (xs.hi - xs.lo) * (x1 - x0);
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, x, y0);
    cairo_line_to(cr, x, y1);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    vbox::draw::showText(cr, x, y0 + 8, decadeLabel(e), 0.5, 0);
  }
  for (double e = ys.lo; e <= ys.hi; ++e) {
    const double y = y0 + (e - ys.lo) / (ys.hi - ys.lo) * (y1 - y0);
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, x0, y);
    cairo_line_to(cr, x1, y);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    vbox::draw::showText(cr, x0 - 8, y, decadeLabel(e), 1, 0.5);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.5);
  cairo_rectangle(cr, x0, y1, x1 - x0, y0 - y1);
  cairo_stroke(cr);
  cairo_set_font_size(cr, 15);
  vbox::draw::showText(cr, (x0 + x1) / 2, kHeight - 25, "run time (s, log scale)", 0.5, 0.5);
  vbox::draw::showText(cr, kWidth / 2.0, 22, title, 0.5, 0.5);
  cairo_save(cr);
  cairo_translate(cr, 25, (y0 + y1) / 2);
  cairo_rotate(cr, -M_PI / 2);
  vbox::draw::showText(cr, 0, 0, yLabel + " (log scale)", 0.5, 0.5);
  cairo_restore(cr);

  // Series: points, joined, labelled; legend at the top right.
  cairo_set_font_size(cr, 12);
  for (std::size_t s = 0; s < series.size(); ++s) {
    const double *c = kColours[s % 3];
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    bool first = true;
    for (const PlotPoint &p : series[s].points) {
      if (!(p.error > 0 && p.runSeconds > 0 && std::isfinite(p.error)))
        continue;
      const double x = xs.map(p.runSeconds, x0, x1), y = ys.map(p.error, y0, y1);
      first ? cairo_move_to(cr, x, y) : cairo_line_to(cr, x, y);
      first = false;
    }
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    for (const PlotPoint &p : series[s].points) {
      if (!(p.error > 0 && p.runSeconds > 0 && std::isfinite(p.error)))
        continue;
      const double x = xs.map(p.runSeconds, x0, x1), y = ys.map(p.error, y0, y1);
      cairo_arc(cr, x, y, 5, 0, 2 * M_PI);
      cairo_fill(cr);
      vbox::draw::showText(cr, x + 8, y - 8, p.label, 0, 0.5);
    }
    const double ly = y1 + 18 + 20.0 * static_cast<double>(s);
    cairo_arc(cr, x1 - 200, ly, 5, 0, 2 * M_PI);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    vbox::draw::showText(cr, x1 - 188, ly, series[s].name, 0, 0.5);
  }
  cairo_destroy(cr);
  const cairo_status_t status = cairo_surface_write_to_png(surface, path.c_str());
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) {
    why = std::string("cannot write ") + path + ": " + cairo_status_to_string(status);
    return false;
  }
  return true;
}

} // namespace vbox::study
