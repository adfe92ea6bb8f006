// Uniform cell grid: bounding box, counting sort of particles into cells.
#include "neighbour/CellGrid.h"

namespace vbox {

void CellGrid::build(const double *x, const double *y, std::size_t n, double minCell) {
  double xmin = 0.0, xmax = 0.0, ymin = 0.0, ymax = 0.0;
  if (n > 0) {
    xmin = xmax = x[0];
    ymin = ymax = y[0];
  }
  for (std::size_t i = 1; i < n; ++i) {
    xmin = std::min(xmin, x[i]);
    xmax = std::max(xmax, x[i]);
    ymin = std::min(ymin, y[i]);
    ymax = std::max(ymax, y[i]);
  }
  cell_ = minCell > 0.0 ? minCell : 1.0;
  double maxCells = 4.0 * static_cast<double>(n) + 64.0;
  auto cellsFor = [&](double c) {
    return (std::floor((xmax - xmin) / c) + 1.0) * (std::floor((ymax - ymin) / c) + 1.0);
  };
  while (cellsFor(cell_) > maxCells)
    cell_ *= 2.0;
  x0_ = xmin;
  y0_ = ymin;
  nx_ = static_cast<int64_t>(std::floor((xmax - xmin) / cell_)) + 1;
  ny_ = static_cast<int64_t>(std::floor((ymax - ymin) / cell_)) + 1;
  start_.assign(static_cast<std::size_t>(nx_ * ny_ + 1), 0);
  pointCellX_.resize(n);
  pointCellY_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    pointCellX_[i] = static_cast<uint32_t>(cellX(x[i]));
    pointCellY_[i] = static_cast<uint32_t>(cellY(y[i]));
    ++start_[cellIndex(i) + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c)
    start_[c] += start_[c - 1];
  items_.resize(n);
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    items_[fill_[cellIndex(i)]++] = static_cast<uint32_t>(i);
}

} // namespace vbox
