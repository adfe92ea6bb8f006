// The half list sliced by rows for the sliced force pass (vbox_kernel_view.sliceStart,
// docs/performance.md "The sliced pair list in the engine"), built per kernel chunk, and the
// kernels' working copy of the pair state (shear history, body B's records, elastic bonds) in
// slot order, loaded from and stored back to the list's pair order and the bond table.
#ifndef VBOX_NEIGHBOUR_PAIRSLICES_H
#define VBOX_NEIGHBOUR_PAIRSLICES_H

#include "vbox_kernel.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace vbox {

class VerletList;
struct BondTable;

/// Within each kernel chunk the rows that have pairs are ordered by length (longest first,
/// ascending index among equal lengths: a counting sort) and cut into slices of
/// VBOX_SLICE_LANES rows; a slice stores its rows' entries column by column (vbox_kernel.h).
/// The slots are derived from the list like its transpose: the list's pair order stays the
/// one every reader and SAV see, and `store` brings the kernels' values back to it.
class PairSlices {
public:
  static constexpr uint32_t kLanes = VBOX_SLICE_LANES;
  std::vector<uint32_t> granuleSlice, sliceStart, sliceRows, sliceRowLen, sliceRealRows;
  std::vector<uint32_t> slotJ;
  /// The slot of each pair entry, and the list's inPair and inPairByCount through it.
  std::vector<uint32_t> pairSlot, inSlot, inSlotByCount;
  /// The working copy: what pairFs, pairB and the intact elastic bonds hold, by slot (body
  /// B's records with one zero record more, for the gather's vector load of the last one).
  std::vector<double> slotFs;
  std::vector<PairForce> slotB;
  std::vector<uint64_t> slotBondIntact;
  std::vector<double> slotBondFn, slotBondFs, slotBondM;
  std::vector<uint32_t> slotBondParams;

  /// Slice the list's rows within each chunk [chunkBegin[c], chunkBegin[c + 1]) (the
  /// chunks start at multiples of `granule`, the last one ends at the particle count).
  void build(const VerletList &list, const std::vector<uint64_t> &chunkBegin, uint64_t granule);
  /// Copy the pair state into slot order (after build, or after the state was edited).
  /// Both copies run per kernel chunk on `threads` threads (the team's split of the chunks,
  /// so a chunk's slots stay in the cache of the core that runs its forces).
  void load(const VerletList &list, const BondTable &bonds, int threads = 1);
  /// Write the working copy back: shear history and body B's records in pair order, each
  /// bond intact at `load` with its new forces (and broken if the pass broke it).
  void store(VerletList &list, BondTable &bonds, int threads = 1) const;
  std::size_t slotCount() const { return slotJ.size(); }

private:
  static constexpr uint32_t kPadding = UINT32_MAX;
  std::vector<uint32_t> slotK_;          // the pair entry of each slot, or kPadding
  std::vector<std::size_t> chunkSlot_;   // the first slot of each kernel chunk, then the count
  std::vector<uint32_t> byLength_, count_; // the counting sort's buffers
};

} // namespace vbox

#endif
