// topSurface(): column-bin maxima of particle tops (TopSurface.h).
#include "draw/TopSurface.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vbox::draw {

std::vector<std::vector<SurfacePoint>> topSurface(const io::ParticleColumns &p, double binWidth) {
  std::vector<std::vector<SurfacePoint>> runs;
  if (p.size() == 0)
    return runs;
  double left = std::numeric_limits<double>::infinity(), right = -left, rmax = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    left = std::min(left, p.x[i] - p.radius[i]);
    right = std::max(right, p.x[i] + p.radius[i]);
    rmax = std::max(rmax, p.radius[i]);
  }
  if (binWidth <= 0)
    binWidth = 2 * rmax;
  size_t bins = static_cast<size_t>(std::ceil((right - left) / binWidth)) + 1;
  const double none = -std::numeric_limits<double>::infinity();
  std::vector<double> top(bins, none);
  for (size_t i = 0; i < p.size(); ++i) {
    size_t b = std::min(bins - 1, static_cast<size_t>((p.x[i] - left) / binWidth));
    top[b] = std::max(top[b], p.y[i] + p.radius[i]);
  }
  std::vector<SurfacePoint> run;
  for (size_t b = 0; b < bins; ++b) {
    if (top[b] == none) {
      if (!run.empty())
        runs.push_back(std::move(run));
      run.clear();
      continue;
    }
    run.push_back(SurfacePoint{left + (static_cast<double>(b) + 0.5) * binWidth, top[b]});
  }
  if (!run.empty())
    runs.push_back(std::move(run));
  return runs;
}

} // namespace vbox::draw
