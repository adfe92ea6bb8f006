// The bonds of a world (PHYSICS.md §7, §8) as two parallel arrays with one index, the records
// the step reads and writes and the cold ones it never reads, and the parameters they share
// (docs/performance.md "Bond hot/cold split", "Bond parameters shared").
#ifndef VBOX_ENGINE_BONDTABLE_H
#define VBOX_ENGINE_BONDTABLE_H

#include "vbox_kernel.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace vbox {

static_assert(sizeof(BondState) == 32, "the step's bond record is 4 words (vbox_kernel.h)");

/// `hot[k]` (the kernels' vbox_kernel_view::bonds) and `cold[k]` are bond k, and
/// `params[hot[k].params]` its parameters. The table is kept sorted by (cold.a, cold.b), which
/// is the order in which the pair loop meets the bonds; after every sort bonds with
/// bit-identical parameters share one record (shareParams).
struct BondTable {
  std::vector<BondState> hot;
  std::vector<BondCold> cold;
  std::vector<BondParams> params;
  /// Set by shareParams when sharing saves too little (the scene's radii are continuous) and
  /// every bond keeps a record of its own, bond k's being params[k] (hot[k].params == k); then
  /// the step finds the record without reading hot[k] first. Cleared by every other change.
  bool paramsByBond = false;

  std::size_t size() const { return hot.size(); }
  const BondParams &paramsOf(std::size_t k) const { return params[hot[k].params]; }
  uint32_t kind(std::size_t k) const { return paramsOf(k).kind; }
  /// An empty bond (for the caller to fill; parameters of its own, zero but the kind) between
  /// particles a < b, at the end.
  void append(uint32_t a, uint32_t b, uint32_t kind = 0);
  /// The bonds of `more`, at the end.
  void append(const BondTable &more);
  /// Give bond k parameters of its own (a copy of its present ones) and return them, to be
  /// changed; the next sort shares them again if they equal another bond's.
  BondParams &ownParams(std::size_t k);
  /// Make bond k a fresh, unloaded bond of `kind` between the same particles (its cold fields
  /// but the ends zero) and return its own parameters (zero but the kind), to be filled.
  BondParams &reset(std::size_t k, uint32_t kind);
  /// Bond k as an intact bond of `bondKind`, for its parameters to be (re)filled: one of
  /// another kind or a broken one starts afresh (reset), an intact one of this kind keeps its
  /// forces and gets parameters of its own (ownParams). Returns those parameters.
  BondParams &remakeAs(std::size_t k, uint32_t bondKind);
  /// Sort by (a, b) (the pairs are unique, so the order is fully determined), then
  /// shareParams().
  void sortByEnds();
  /// One record for every distinct (bit for bit) parameter set, in the order of first use by
  /// the bonds (so the step reads them in order), unless that saves less than 3/4 of the
  /// records: then one per bond, in bond order (paramsByBond). Records no bond uses go.
  void shareParams();
  /// Index of the bond (a, b) in the sorted table, or -1.
  int64_t find(uint32_t a, uint32_t b) const;
  uint64_t intactCount() const;
  /// Follow particles that moved from index old to oldToNew[old] (-1: deleted): drop the
  /// bonds of deleted particles, keep a < b (a swap turns the moment to the other end) and
  /// sort again.
  void remap(const std::vector<int64_t> &oldToNew);
  /// Whether both arrays have one entry per bond, the ends are sorted pairs a < b < n and
  /// every bond's parameters exist (bond k's at k with paramsByBond).
  bool consistentFor(std::size_t n) const;

private:
  /// The sort's permutation, applied to hot and cold in place.
  void permuteToSortedEnds();
};

} // namespace vbox

#endif
