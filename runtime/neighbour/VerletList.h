// Verlet neighbour lists with a skin (ARCHITECTURE.md §3): half ball-ball list in CSR, the
// incoming transpose for the fixed-order gather, ball-wall candidates, and contact history.
#ifndef VBOX_NEIGHBOUR_VERLETLIST_H
#define VBOX_NEIGHBOUR_VERLETLIST_H

#include "neighbour/CellGrid.h"
#include "vbox_kernel.h"

#include <cstdint>
#include <vector>

namespace vbox {

class ParticleStore;
class Walls;
struct BondTable;

/// One pair's or ball-wall entry's history while `VerletList::remap` re-keys it.
struct HistoryEntry {
  uint32_t row, partner;
  double fs;
};

/// Contact history invariant: the shear force of pair (i, j), i < j, and of ball-wall entry
/// (i, wall) is keyed by the pair, not by its slot. A rebuild merges the old rows into the
/// new ones (rows are sorted by partner, so a two-pointer walk suffices), and a particle
/// reordering (`remap`) re-keys the history before the next build. So history survives
/// rebuilds, re-sorting and deletion, and no result depends on the list's slot order.
class VerletList {
public:
  std::vector<uint32_t> pairOffset, pairJ, inOffset, inPair;
  /// Owner (row i) of pair entry k, for the force kernel's flat loop; derived from the
  /// offsets like the transpose.
  std::vector<uint32_t> pairI;
  /// The incoming gather's order: each block of VBOX_GATHER_BLOCK particles sorted stably by
  /// incoming count, with the buckets' starts (vbox_kernel.h); derived from inOffset.
  std::vector<uint32_t> inByCount, inCountStart;
  /// Each block's incoming entries in that order (vbox_kernel.h), so the gather streams them.
  std::vector<uint32_t> inPairByCount;
  std::vector<double> pairFs;
  /// Body B's side of each pair entry (force on j, moment added to j), one record a pair
  /// and one more (zero) after them, which the gather's vector load of the last one reads.
  std::vector<PairForce> pairB;
  std::vector<int32_t> pairBond;
  std::vector<uint32_t> wallOffset, wallIndex;
  /// Owner (particle) of wall entry e, derived from wallOffset like pairI.
  std::vector<uint32_t> wallI;
  std::vector<double> wallFs, wallFx, wallFy, wallM;
  std::vector<double> x0, y0;

  /// Build the lists for the current positions: pairs within R_i + R_j + skin, every intact
  /// bonded pair whatever its distance, walls within R + skin. `bonds` must be sorted by
  /// (a, b). Parallel over fixed chunks of `chunkSize` particles.
  void build(const ParticleStore &p, const Walls &walls, const BondTable &bonds, double skin,
             uint64_t chunkSize, int threads);

  /// Re-key the history after particles moved from index old to oldToNew[old] (-1: deleted).
  /// The next call must be build().
  void remap(const std::vector<int64_t> &oldToNew, std::size_t newCount);

  /// Drop all history (e.g. after a restore that brings its own).
  void clear();

  /// After a SAV restore filled pairOffset, pairJ, pairFs, pairBond, wallOffset, wallIndex,
  /// wallFs, x0 and y0 as saved (and optionally the last forces pairB ... wallM): check them
  /// against n particles, nBonds bonds and nWalls walls, rebuild the transpose and the force
  /// arrays not given, and set the build count. False (lists cleared) if anything is
  /// inconsistent.
  bool completeRestore(std::size_t n, std::size_t nBonds, std::size_t nWalls, uint64_t builds);

  std::size_t pairCount() const { return pairJ.size(); }
  uint64_t builds() const { return builds_; }

private:
  /// Buffers one build leaves to the next, which reuses their capacity instead of
  /// allocating (and zeroing) them again. A copy of the lists starts without them.
  struct Scratch {
    struct ChunkRows {
      std::vector<uint32_t> count, j, wallCount, wall, near, walls, nearWall;
      std::vector<double> fs, wallFs;
      std::vector<int32_t> bond;
    };
    std::vector<ChunkRows> rows;
    std::vector<double> cellX, cellY, cellR; // particles' x, y, R in the grid's item order
    std::vector<uint32_t> oldOffset, oldJ, oldWallOffset, oldWall;
    std::vector<double> oldFs, oldWallFs;
    std::vector<std::vector<uint32_t>> slot;
    std::vector<HistoryEntry> history; // remap's entries
    Scratch() = default;
    Scratch(const Scratch &) {}
    Scratch &operator=(const Scratch &) { return *this; }
    Scratch(Scratch &&) = default;
    Scratch &operator=(Scratch &&) = default;
  };
  void finishLists(std::size_t n, int threads);
  CellGrid grid_;
  Scratch scratch_;
  uint64_t builds_ = 0;
};

} // namespace vbox

#endif
