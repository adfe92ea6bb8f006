// The shared cairo helpers (CairoSupport.h).
#include "draw/CairoSupport.h"

#include <cmath>

namespace vbox::draw {

double niceLength(double limit) {
  double p = std::pow(10.0, std::floor(std::log10(limit)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= limit)
      return m * p;
  return p;
}

std::vector<double> ticks(double lo, double hi, double step) {
  std::vector<double> t;
  if (step <= 0)
    return t;
  double eps = 1e-9 * (hi - lo);
  for (long long k = static_cast<long long>(std::ceil((lo - eps) / step));; ++k) {
    double v = static_cast<double>(k) * step;
    if (v > hi + eps || t.size() > 10000)
      break;
    t.push_back(v);
  }
  return t;
}

void showText(cairo_t *cr, double x, double y, const std::string &text, double alignX, double alignY) {
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  cairo_move_to(cr, x - alignX * ext.width - ext.x_bearing, y - alignY * ext.height - ext.y_bearing);
  cairo_show_text(cr, text.c_str());
}

cairo_status_t appendToString(void *closure, const unsigned char *data, unsigned int length) {
  static_cast<std::string *>(closure)->append(reinterpret_cast<const char *>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

} // namespace vbox::draw
