// GenPlacement: random sequential placement with a decided saturation (LANGUAGE.md §3 GEN).
//
// Two structures:
//  - DiskGrid, a uniform grid of side g >= 2·rmax over the GEN rectangle holding every disk
//    that could touch a generated one (existing disks near the rectangle and the generated
//    ones). A disk of radius <= rmax sits in the cell of its centre (clamped to the grid), so
//    a candidate overlaps only disks in its 3×3 block; a larger existing disk is listed in
//    every cell its reach (radius + rmax) covers, and a candidate checks its own cell's list.
//    A covering test (is a cell of the radius bookkeeping inside one disk's exclusion zone?)
//    searches the same neighbourhood around the cell's centre: a covering disk is within
//    r + rj of it.
//  - RadiusClass, one per distinct radius: first plain darts over its valid centre rectangle;
//    after kPlainMisses consecutive rejections, a list of equal cells tiling that rectangle
//    that may still hold available space (level 0 sides <= √2·r, so a cell holding a centre
//    of this radius is covered by it). A dart picks a cell uniformly; a rejected dart drops
//    its cell if the disk that rejected it covers the cell, and after as many kept
//    rejections as half the cells, every cell is split into 2 × 2 and the children one disk
//    covers are dropped.
// Everything is sequential and draws from one Random, so a seed fixes the result.
#include "generate/GenPlacement.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace vbox {

namespace {

constexpr std::uint32_t kPlainMisses = 32; // consecutive plain-dart rejections before cells
constexpr int kMaxLevel = 40;              // finest cells are 2^-40 of the first
constexpr int kSplitLevels = 1;            // levels per refinement: 2 × 2 children
constexpr std::int64_t kSplit = std::int64_t{1} << kSplitLevels;

/// An upper bound on what GEN can place: NUM, and what the densest packing of the smallest
/// disks (a fraction π/√12) holds in the rectangle.
double mostThatFit(const GenRequest& req) {
  const double rmin = *std::min_element(req.radii.begin(), req.radii.end());
  const double densest =
      0.9069 * (req.xMax - req.xMin) * (req.yMax - req.yMin) / (std::numbers::pi * rmin * rmin);
  return std::min(densest, static_cast<double>(req.num));
}

class DiskGrid {
public:
  DiskGrid(const GenRequest& req, double rmax, ExistingDisks existing) : rmax_(rmax) {
    const double w = req.xMax - req.xMin, h = req.yMax - req.yMin;
    // Cells no smaller than 2·rmax (3×3 search suffices) and no more numerous than about
    // the particles that can be there, so a huge rectangle with a small NUM stays small.
    const double expected = mostThatFit(req) + static_cast<double>(existing.x.size());
    g_ = std::max(2.0 * rmax, std::sqrt(w * h / std::max(1.0, expected)));
    x0_ = req.xMin;
    y0_ = req.yMin;
    nx_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(w / g_)));
    ny_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(h / g_)));
    cells_.resize(static_cast<std::size_t>(nx_ * ny_));

    std::vector<std::size_t> big;
    for (std::size_t j = 0; j < existing.x.size(); ++j) {
      const double xj = existing.x[j], yj = existing.y[j], rj = existing.r[j];
      const double reach = rj + rmax; // a generated disk overlaps j only within this distance
      if (!std::isfinite(xj) || !std::isfinite(yj) || !std::isfinite(rj))
        continue; // a broken state is the instability guard's to report, not a grid cell
      if (xj + reach <= req.xMin || xj - reach >= req.xMax || yj + reach <= req.yMin ||
          yj - reach >= req.yMax)
        continue;
      if (rj <= rmax)
        insert(xj, yj, rj);
      else
        big.push_back(j);
    }
    buildBigLists(existing, big);
  }

  void insert(double x, double y, double r) {
    Cell& c = cells_[cellOf(x, y)];
    if (c.count < kInline) {
      c.disk[c.count++] = Disk{x, y, r};
      return;
    }
    overflow_.push_back(Overflow{Disk{x, y, r}, c.overflow});
    c.overflow = static_cast<std::int32_t>(overflow_.size() - 1);
  }

  struct Disk {
    double x, y, r;
  };

  /// The first disk that a disk of radius r at (x, y) would overlap (centre distance < sum
  /// of radii), or null.
  const Disk* firstOverlap(double x, double y, double r) const {
    return findNear(x, y, [&](const Disk& d) {
      const double dx = x - d.x, dy = y - d.y, s = r + d.r;
      return dx * dx + dy * dy < s * s;
    });
  }

  /// Appends to `out` the disks whose exclusion zone for a new disk of radius r reaches
  /// within `pad` of (x, y): the only ones that can cover a rectangle of half-diagonal <= pad
  /// centred there. pad + r must be <= 2·rmax (a 3×3 search), which holds for the cells of
  /// every radius class (half-diagonal <= r).
  void gather(double x, double y, double r, double pad, std::vector<Disk>& out) const {
    findNear(x, y, [&](const Disk& d) {
      const double dx = x - d.x, dy = y - d.y, s = r + d.r + pad;
      if (dx * dx + dy * dy < s * s)
        out.push_back(d);
      return false;
    });
  }

  /// Is the rectangle [xa, xb] × [ya, yb] inside the exclusion zone of disk d for a new disk
  /// of radius r (all four corners closer than r + rd; the zone is convex)?
  static bool covers(const Disk& d, double xa, double xb, double ya, double yb, double r) {
    const double reach = (r + d.r) * (r + d.r);
    auto in = [&](double x, double y) {
      const double dx = x - d.x, dy = y - d.y;
      return dx * dx + dy * dy < reach;
    };
    return in(xa, ya) && in(xb, ya) && in(xa, yb) && in(xb, yb);
  }

private:
  // Disks inline in their cell, one cache line per cell: a 3×3 search reads three runs of
  // adjacent lines instead of chasing one pointer per disk (GEN is memory-bound at 10^6
  // particles). A cell of side 2·rmax holds about one disk; extra ones go to an overflow list.
  static constexpr int kInline = 2;
  struct alignas(64) Cell {
    Disk disk[kInline];
    std::int32_t count = 0;
    std::int32_t overflow = -1;
  };
  static_assert(sizeof(Cell) == 64);
  struct Overflow {
    Disk disk;
    std::int32_t next;
  };

  /// The first disk, among those that may be within 2·rmax of (x, y) and the large existing
  /// disks whose reach covers the cell of (x, y), for which f holds; null if none.
  template <class F> const Disk* findNear(double x, double y, F&& f) const {
    const std::int64_t cx = column(x), cy = row(y);
    const std::int64_t i0 = std::max<std::int64_t>(0, cx - 1), i1 = std::min(nx_ - 1, cx + 1);
    for (std::int64_t j = std::max<std::int64_t>(0, cy - 1); j <= std::min(ny_ - 1, cy + 1); ++j)
      for (std::int64_t i = i0; i <= i1; ++i) {
        const Cell& c = cells_[static_cast<std::size_t>(j * nx_ + i)];
        for (int k = 0; k < c.count; ++k)
          if (f(c.disk[k]))
            return &c.disk[k];
        for (std::int32_t o = c.overflow; o >= 0; o = overflow_[o].next)
          if (f(overflow_[o].disk))
            return &overflow_[o].disk;
      }
    if (!bigStart_.empty()) {
      const std::size_t c = static_cast<std::size_t>(cy * nx_ + cx);
      for (std::uint32_t b = bigStart_[c]; b < bigStart_[c + 1]; ++b)
        if (f(big_[bigList_[b]]))
          return &big_[bigList_[b]];
    }
    return nullptr;
  }

  std::int64_t column(double x) const {
    const double f = std::floor((x - x0_) / g_);
    return static_cast<std::int64_t>(std::clamp(f, 0.0, static_cast<double>(nx_ - 1)));
  }
  std::int64_t row(double y) const {
    const double f = std::floor((y - y0_) / g_);
    return static_cast<std::int64_t>(std::clamp(f, 0.0, static_cast<double>(ny_ - 1)));
  }
  std::size_t cellOf(double x, double y) const {
    return static_cast<std::size_t>(row(y) * nx_ + column(x));
  }

  /// Existing disks larger than rmax: listed (CSR) in every cell within their reach.
  void buildBigLists(ExistingDisks existing, const std::vector<std::size_t>& big) {
    if (big.empty())
      return;
    const std::size_t cells = cells_.size();
    std::vector<std::uint32_t> count(cells + 1, 0);
    auto forCells = [&](std::size_t j, auto&& f) {
      const double reach = existing.r[j] + rmax_;
      const std::int64_t i0 = column(existing.x[j] - reach), i1 = column(existing.x[j] + reach);
      const std::int64_t j0 = row(existing.y[j] - reach), j1 = row(existing.y[j] + reach);
      for (std::int64_t b = j0; b <= j1; ++b)
        for (std::int64_t a = i0; a <= i1; ++a)
          f(static_cast<std::size_t>(b * nx_ + a));
    };
    for (std::size_t j : big)
      forCells(j, [&](std::size_t c) { ++count[c + 1]; });
    bigStart_.assign(cells + 1, 0);
    for (std::size_t c = 0; c < cells; ++c)
      bigStart_[c + 1] = bigStart_[c] + count[c + 1];
    bigList_.resize(bigStart_[cells]);
    std::vector<std::uint32_t> fill(bigStart_.begin(), bigStart_.end() - 1);
    for (std::size_t j : big) {
      const std::uint32_t k = static_cast<std::uint32_t>(big_.size());
      big_.push_back(Disk{existing.x[j], existing.y[j], existing.r[j]});
      forCells(j, [&](std::size_t c) { bigList_[fill[c]++] = k; });
    }
  }

  double rmax_, g_ = 1, x0_ = 0, y0_ = 0;
  std::int64_t nx_ = 1, ny_ = 1;
  std::vector<Cell> cells_;
  std::vector<Overflow> overflow_;
  std::vector<std::uint32_t> bigStart_, bigList_;
  std::vector<Disk> big_;
};

enum class Outcome { Placed, Rejected, Exhausted };


/// The available-space bookkeeping of one radius.
class RadiusClass {
public:
  RadiusClass(double r, std::uint64_t weight, const GenRequest& req)
      : r_(r), weight_(weight), vx0_(req.xMin + r), vx1_(req.xMax - r), vy0_(req.yMin + r),
        vy1_(req.yMax - r), live_(vx0_ <= vx1_ && vy0_ <= vy1_) {}

  double radius() const { return r_; }
  std::uint64_t weight() const { return weight_; }
  bool live() const { return live_; }

  /// One dart. On Placed, (x, y) is the new centre (not yet inserted into the grid).
  Outcome dart(const DiskGrid& grid, Random& random, double& x, double& y) {
    assert(live_);
    if (!cellMode_) {
      x = vx0_ + (vx1_ - vx0_) * random.uniform();
      y = vy0_ + (vy1_ - vy0_) * random.uniform();
      if (!grid.firstOverlap(x, y, r_)) {
        plainMisses_ = 0;
        return Outcome::Placed;
      }
      if (++plainMisses_ >= kPlainMisses)
        startCells(grid);
      return live_ ? Outcome::Rejected : Outcome::Exhausted;
    }
    const std::size_t slot = static_cast<std::size_t>(random.below(cells_.size()));
    const Cell c = cells_[slot];
    x = vx0_ + static_cast<double>(c.i) * sx_ + sx_ * random.uniform();
    y = vy0_ + static_cast<double>(c.j) * sy_ + sy_ * random.uniform();
    const DiskGrid::Disk* hit = nullptr;
    if (x <= vx1_ && y <= vy1_) {
      hit = grid.firstOverlap(x, y, r_);
      if (!hit) {
        drop(slot); // a cell's diagonal is <= 2r: a disk of this radius in it covers it
        return Outcome::Placed;
      }
    }
    // The disk that rejected the dart is the likeliest to cover the whole cell.
    if (hit && coveredBy(*hit, c))
      drop(slot);
    else if (++misses_ >= cells_.size() / 2)
      refine(grid);
    return live_ ? Outcome::Rejected : Outcome::Exhausted;
  }

private:
  struct Cell {
    std::int64_t i, j;
  };

  void drop(std::size_t slot) {
    cells_[slot] = cells_.back();
    cells_.pop_back();
    if (cells_.empty())
      live_ = false;
  }

  /// Cell c's rectangle, clamped to the valid centre rectangle against rounding.
  void bounds(Cell c, double& xa, double& xb, double& ya, double& yb) const {
    xa = vx0_ + static_cast<double>(c.i) * sx_;
    ya = vy0_ + static_cast<double>(c.j) * sy_;
    xb = std::min(xa + sx_, vx1_);
    yb = std::min(ya + sy_, vy1_);
  }

  bool coveredBy(const DiskGrid::Disk& d, Cell c) const {
    double xa, xb, ya, yb;
    bounds(c, xa, xb, ya, yb);
    return DiskGrid::covers(d, xa, xb, ya, yb, r_);
  }

  /// Is cell c covered by one of `near` (disks gathered around a cell containing c)?
  bool coveredByAny(const std::vector<DiskGrid::Disk>& near, Cell c) const {
    for (const DiskGrid::Disk& d : near)
      if (coveredBy(d, c))
        return true;
    return false;
  }

  /// Collects into near_ the disks that can cover any part of the rectangle.
  void gatherAround(const DiskGrid& grid, double xa, double xb, double ya, double yb) {
    near_.clear();
    grid.gather(0.5 * (xa + xb), 0.5 * (ya + yb), r_,
                0.5 * std::sqrt((xb - xa) * (xb - xa) + (yb - ya) * (yb - ya)), near_);
  }

  /// Level 0: nx × ny equal cells tiling the valid centre rectangle exactly, sides at most
  /// √2·r (a zero-width rectangle, GEN exactly one diameter wide, gives zero-width cells).
  void startCells(const DiskGrid& grid) {
    cellMode_ = true;
    const double w = vx1_ - vx0_, h = vy1_ - vy0_, side = std::sqrt(2.0) * r_;
    const std::int64_t nx = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(w / side)));
    const std::int64_t ny = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(h / side)));
    sx_ = w / static_cast<double>(nx);
    sy_ = h / static_cast<double>(ny);
    maxLevel_ = kMaxLevel;
    while (maxLevel_ > 0 && (std::max(nx, ny) >> (62 - maxLevel_)) != 0)
      --maxLevel_;
    for (std::int64_t j = 0; j < ny; ++j)
      for (std::int64_t i = 0; i < nx; ++i) {
        double xa, xb, ya, yb;
        bounds(Cell{i, j}, xa, xb, ya, yb);
        gatherAround(grid, xa, xb, ya, yb);
        if (!coveredByAny(near_, Cell{i, j}))
          cells_.push_back(Cell{i, j});
      }
    misses_ = 0;
    live_ = !cells_.empty();
  }

  /// Splits every cell into kSplit × kSplit children and keeps those no single disk covers.
  /// The children's coverers are among the parent's, gathered once per parent.
  void refine(const DiskGrid& grid) {
    if (level_ + kSplitLevels > maxLevel_) {
      // What is left are slivers narrower than 2^-40 of a radius: call the radius exhausted.
      cells_.clear();
      live_ = false;
      return;
    }
    std::vector<Cell> children;
    children.reserve(cells_.size() * 4);
    for (const Cell& c : cells_) {
      double xa, xb, ya, yb;
      bounds(c, xa, xb, ya, yb);
      gatherAround(grid, xa, xb, ya, yb);
      sx_ /= kSplit;
      sy_ /= kSplit;
      for (std::int64_t b = 0; b < kSplit; ++b)
        for (std::int64_t a = 0; a < kSplit; ++a) {
          const Cell child{kSplit * c.i + a, kSplit * c.j + b};
          if (!coveredByAny(near_, child))
            children.push_back(child);
        }
      sx_ *= kSplit;
      sy_ *= kSplit;
    }
    level_ += kSplitLevels;
    sx_ /= kSplit;
    sy_ /= kSplit;
    cells_.swap(children);
    misses_ = 0;
    live_ = !cells_.empty();
  }

  double r_;
  std::uint64_t weight_;
  double vx0_, vx1_, vy0_, vy1_; // valid centre rectangle
  bool live_;
  bool cellMode_ = false;
  std::uint32_t plainMisses_ = 0;
  std::vector<Cell> cells_;
  double sx_ = 0, sy_ = 0; // cell sides at the current level
  std::vector<DiskGrid::Disk> near_; // scratch of gatherAround
  int level_ = 0, maxLevel_ = kMaxLevel;
  std::size_t misses_ = 0;
};

} // namespace

std::optional<InputError> validateGen(const GenRequest& req) {
  if (req.radii.empty())
    return InputError{"GEN needs at least one radius after RAD DISCRETE"};
  for (double r : req.radii)
    if (!std::isfinite(r) || !(r > 0))
      return InputError{"GEN radius " + numberText(r) + " must be a positive finite number"};
  if (!std::isfinite(req.xMin) || !std::isfinite(req.xMax) || !std::isfinite(req.yMin) ||
      !std::isfinite(req.yMax))
    return InputError{"GEN rectangle bounds must be finite numbers"};
  if (!(req.xMin < req.xMax))
    return InputError{"GEN x (" + numberText(req.xMin) + " " + numberText(req.xMax) +
                      ") is empty: the first bound must be below the second"};
  if (!(req.yMin < req.yMax))
    return InputError{"GEN y (" + numberText(req.yMin) + " " + numberText(req.yMax) +
                      ") is empty: the first bound must be below the second"};
  const double most = mostThatFit(req);
  if (most > static_cast<double>(kMaxGenParticles))
    return InputError{"GEN could make up to " + numberText(std::floor(most)) +
                      " particles (more than " + std::to_string(kMaxGenParticles) +
                      "); lower NUM or check RAD and the rectangle's units"};
  return std::nullopt;
}

GenResult placeParticles(const GenRequest& req, ExistingDisks existing, Random& random) {
  assert(!validateGen(req));
  assert(existing.x.size() == existing.y.size() && existing.x.size() == existing.r.size());
  GenResult result;
  if (req.num == 0)
    return result;

  // One class per distinct radius, in ascending order, weighted by how often it is listed.
  std::vector<double> sorted = req.radii;
  std::sort(sorted.begin(), sorted.end());
  std::vector<RadiusClass> classes;
  for (std::size_t i = 0; i < sorted.size();) {
    std::size_t k = i;
    while (k < sorted.size() && sorted[k] == sorted[i])
      ++k;
    classes.emplace_back(sorted[i], k - i, req);
    i = k;
  }
  DiskGrid grid(req, sorted.back(), existing);

  const auto expect = static_cast<std::size_t>(mostThatFit(req));
  result.x.reserve(expect);
  result.y.reserve(expect);
  result.r.reserve(expect);

  while (result.x.size() < req.num) {
    std::uint64_t totalWeight = 0;
    for (const RadiusClass& c : classes)
      if (c.live())
        totalWeight += c.weight();
    if (totalWeight == 0) {
      result.full = true;
      break;
    }
    std::uint64_t pick = random.below(totalWeight);
    std::size_t ci = 0;
    while (!classes[ci].live() || pick >= classes[ci].weight()) {
      if (classes[ci].live())
        pick -= classes[ci].weight();
      ++ci;
    }
    RadiusClass& cls = classes[ci];
    double x = 0, y = 0;
    Outcome outcome;
    do {
      outcome = cls.dart(grid, random, x, y);
      ++result.darts;
    } while (outcome == Outcome::Rejected);
    if (outcome == Outcome::Placed) {
      grid.insert(x, y, cls.radius());
      result.x.push_back(x);
      result.y.push_back(y);
      result.r.push_back(cls.radius());
    }
  }
  return result;
}

} // namespace vbox
