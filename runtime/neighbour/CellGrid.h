// Uniform cell grid for contact detection (ARCHITECTURE.md §3): cell >= 2 r_max + skin.
#ifndef VBOX_NEIGHBOUR_CELLGRID_H
#define VBOX_NEIGHBOUR_CELLGRID_H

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
  int64_t cellX(double x) const;
  int64_t cellY(double y) const;
  /// Particles of cell (cx, cy), which must be inside the grid.
  const uint32_t *begin(int64_t cx, int64_t cy) const { return items_.data() + start_[cy * nx_ + cx]; }
  const uint32_t *end(int64_t cx, int64_t cy) const { return items_.data() + start_[cy * nx_ + cx + 1]; }
  double cellSize() const { return cell_; }

private:
  double x0_ = 0.0, y0_ = 0.0, cell_ = 1.0;
  int64_t nx_ = 1, ny_ = 1;
  std::vector<uint32_t> start_, items_;
};

} // namespace vbox

#endif
