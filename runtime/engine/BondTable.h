// The bonds of a world (PHYSICS.md §7, §8) as two parallel arrays with one index: the records
// the step reads and writes and the cold ones it never reads (docs/performance.md).
#ifndef VBOX_ENGINE_BONDTABLE_H
#define VBOX_ENGINE_BONDTABLE_H

#include "vbox_kernel.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace vbox {

static_assert(sizeof(BondState) == 104, "the step's bond record is 13 words (vbox_kernel.h)");

/// `hot[k]` (the kernels' vbox_kernel_view::bonds) and `cold[k]` are bond k; the table is kept
/// sorted by (cold.a, cold.b), which is the order in which the pair loop meets the bonds.
struct BondTable {
  std::vector<BondState> hot;
  std::vector<BondCold> cold;

  std::size_t size() const { return hot.size(); }
  /// An empty record (kind 0, for the caller to fill) between particles a < b, at the end.
  void append(uint32_t a, uint32_t b);
  /// The bonds of `more`, at the end.
  void append(const BondTable &more);
  /// Sort by (a, b); the pairs are unique, so the order is fully determined.
  void sortByEnds();
  /// Index of the bond (a, b) in the sorted table, or -1.
  int64_t find(uint32_t a, uint32_t b) const;
  uint64_t intactCount() const;
  /// Follow particles that moved from index old to oldToNew[old] (-1: deleted): drop the
  /// bonds of deleted particles, keep a < b (a swap turns the moment to the other end) and
  /// sort again.
  void remap(const std::vector<int64_t> &oldToNew);
  /// Whether both arrays have one entry per bond and the ends are sorted pairs a < b < n.
  bool consistentFor(std::size_t n) const;
};

/// Make (hot, cold) a fresh, unloaded bond of `kind` between the same particles.
void resetBond(BondState &hot, BondCold &cold, uint32_t kind);

} // namespace vbox

#endif
