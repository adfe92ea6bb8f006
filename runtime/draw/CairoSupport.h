// Small cairo helpers shared by the frame drawing (FrameDrawing.h) and the PLOT of histories
// (HistoryPlot.h): round tick steps, tick positions, aligned text, drawing into a string.
#pragma once

#include <cairo.h>

#include <string>
#include <vector>

namespace vbox::draw {

/// A round number (1, 2 or 5 times a power of ten) no larger than `limit` (> 0).
double niceLength(double limit);

/// Tick positions: multiples of `step` within [lo, hi] (with a little slack for rounding).
std::vector<double> ticks(double lo, double hi, double step);

/// `text` placed so that its box's point (alignX, alignY) in [0, 1]^2 sits at (x, y).
void showText(cairo_t *cr, double x, double y, const std::string &text, double alignX, double alignY);

/// cairo write callback appending to the std::string at `closure`.
cairo_status_t appendToString(void *closure, const unsigned char *data, unsigned int length);

} // namespace vbox::draw
