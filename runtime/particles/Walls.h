// Walls (PHYSICS.md §3.2, §2.4): one-sided directed segments with velocity, kn, ks, fric.
#ifndef VBOX_PARTICLES_WALLS_H
#define VBOX_PARTICLES_WALLS_H

#include "vbox_kernel.h"

#include <cstdint>
#include <vector>

namespace vbox {

/// The walls of a world, in creation order. The kernel reads `segments()` directly.
class Walls {
public:
  /// Create wall `id` from P1 to P2 (the active side is the left of P1 -> P2). Returns false
  /// if the id exists or the nodes coincide.
  bool create(int32_t id, double x1, double y1, double x2, double y2, double kn, double ks,
              double fric);
  /// Index of wall `id`, or -1.
  int32_t find(int32_t id) const;
  WallSegment &segment(int32_t index) { return segs_[index]; }
  const std::vector<WallSegment> &segments() const { return segs_; }
  const std::vector<int32_t> &ids() const { return ids_; }
  std::size_t size() const { return segs_.size(); }

  /// Move every wall by its velocity for one step (§2.4) and add to its travelled distance.
  void advance(double dt);
  /// Segment `w` where advance(dt) moves it (the same operations; a wall at rest stays).
  static WallSegment advanced(const WallSegment &w, double dt);
  /// Distance wall `index` has travelled since creation, m.
  double travelled(int32_t index) const { return travelled_[index]; }
  /// Displacement of wall `index` by its velocity since creation (sum of v dt), m; WALL NODES
  /// edits do not count (HIST ... XDISP, YDISP).
  double movedX(int32_t index) const { return movedX_[index]; }
  double movedY(int32_t index) const { return movedY_[index]; }
  /// Recompute the shared-node partners used by end contacts.
  void linkPartners();
  /// Largest node displacement since `markBuilt()`.
  double maxDisplacementSinceBuild() const;
  void markBuilt();
  /// Node P1 of every wall at the last list build (saved for a bit-identical resume).
  const std::vector<double> &builtX1() const { return builtX1_; }
  const std::vector<double> &builtY1() const { return builtY1_; }
  /// Install saved walls (SAV restore); all vectors have one entry per wall. False if the
  /// sizes differ.
  bool restore(std::vector<WallSegment> segments, std::vector<int32_t> ids,
               std::vector<double> travelled, std::vector<double> builtX1,
               std::vector<double> builtY1, std::vector<double> movedX,
               std::vector<double> movedY);

private:
  static void derive(WallSegment &w);
  std::vector<WallSegment> segs_;
  std::vector<int32_t> ids_;
  std::vector<double> travelled_, movedX_, movedY_;
  std::vector<double> builtX1_, builtY1_;
};

} // namespace vbox

#endif
