// Uniform cell grid for contact detection (ARCHITECTURE.md §3): cell >= 2 r_max + skin.
#ifndef VBOX_NEIGHBOUR_CELLGRID_H
#define VBOX_NEIGHBOUR_CELLGRID_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace vbox {

/// Particles binned by a counting sort; within a cell they stay in index order, so every
/// search over the grid is deterministic.
class CellGrid {
public:
  /// Bin n points with cell size at least `minCell`. The grid is coarsened when the
  /// bounding box would need more than 4n + 64 cells (a few particles far away).
  void build(const double *x, const double *y, std::size_t n, double minCell);

  int64_t nx() const { return nx_; }
  int64_t ny() const { return ny_; }
  /// The cell of point i of the last build (points outside the grid's box clamped to its edge).
  int64_t pointCellX(std::size_t i) const { return pointCellX_[i]; }
  int64_t pointCellY(std::size_t i) const { return pointCellY_[i]; }
  /// Particles of cell (cx, cy), which must be inside the grid.
  const uint32_t *begin(int64_t cx, int64_t cy) const { return items_.data() + first(cx, cy); }
  const uint32_t *end(int64_t cx, int64_t cy) const { return items_.data() + first(cx + 1, cy); }
  /// All particles, cell after cell (row-major cells); cell (cx, cy) starts at first(cx, cy).
  const std::vector<uint32_t> &items() const { return items_; }
  std::size_t first(int64_t cx, int64_t cy) const { return start_[cy * nx_ + cx]; }
  double cellSize() const { return cell_; }

private:
  int64_t cellX(double x) const {
    return std::clamp<int64_t>(static_cast<int64_t>(std::floor((x - x0_) / cell_)), 0, nx_ - 1);
  }
  int64_t cellY(double y) const {
    return std::clamp<int64_t>(static_cast<int64_t>(std::floor((y - y0_) / cell_)), 0, ny_ - 1);
  }
  /// Row-major cell number of point i of the build.
  std::size_t cellIndex(std::size_t i) const {
    return static_cast<std::size_t>(pointCellY_[i]) * static_cast<std::size_t>(nx_) + pointCellX_[i];
  }

  double x0_ = 0.0, y0_ = 0.0, cell_ = 1.0;
  int64_t nx_ = 1, ny_ = 1;
  std::vector<uint32_t> start_, items_;
  std::vector<uint32_t> pointCellX_, pointCellY_;
  std::vector<uint32_t> fill_; // build's scratch, kept for the next build
};

} // namespace vbox

#endif
