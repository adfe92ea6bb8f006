// The sliced half list (PairSlices.h): its build by a counting sort per chunk, about one pass
// over the entries, and the working copy's load and store.
#include "neighbour/PairSlices.h"

#include "engine/BondTable.h"
#include "engine/ParallelFor.h"
#include "neighbour/VerletList.h"

#include <algorithm>
#include <cassert>

namespace vbox {

// Three passes, the first and the last per kernel chunk on `threads` threads: each chunk's
// counting sort of its rows (into its own range of byLength_) and its slice and slot counts;
// the chunks' first slice and slot by a scan; each chunk's slices and slots. The slots come
// out as one pass over the chunks in order gives them, for any thread count.
void PairSlices::build(const VerletList &list, const std::vector<uint64_t> &chunkBegin,
                       uint64_t granule, int threads) {
  const std::vector<uint32_t> &offset = list.pairOffset;
  const std::size_t n = offset.size() - 1, granules = (n + granule - 1) / granule;
  const std::size_t chunks = chunkBegin.size() - 1;
  auto length = [&](uint64_t i) { return offset[i + 1] - offset[i]; };
  byLength_.resize(n);
  chunkSlices_.assign(chunks + 1, 0);
  chunkSlot_.assign(chunks + 1, 0);
  withPairs_.resize(chunks);
  parallelFor(chunks, threads, [&](uint64_t c) {
    const uint64_t begin = chunkBegin[c], end = chunkBegin[c + 1];
    assert(begin % granule == 0 && "kernel chunks start at multiples of the granule");
    // Counting sort of the rows by length, longest first (the rows of length 0 last); stable.
    uint32_t longest = 0;
    for (uint64_t i = begin; i < end; ++i)
      longest = std::max(longest, length(i));
    std::vector<uint32_t> count(longest + 2, 0);
    for (uint64_t i = begin; i < end; ++i)
      ++count[longest - length(i)];
    // count[r]: rows of length longest - r; their first position once scanned.
    uint32_t next = static_cast<uint32_t>(begin);
    for (uint32_t r = 0; r <= longest; ++r) {
      const uint32_t rows = count[r];
      count[r] = next;
      next += rows;
    }
    const uint32_t withPairs = count[longest] - static_cast<uint32_t>(begin);
    for (uint64_t i = begin; i < end; ++i)
      byLength_[count[longest - length(i)]++] = static_cast<uint32_t>(i);
    withPairs_[c] = withPairs;
    chunkSlices_[c + 1] = (withPairs + kLanes - 1) / kLanes;
    for (uint32_t first = 0; first < withPairs; first += kLanes)
      chunkSlot_[c + 1] += length(byLength_[begin + first]) * kLanes;
  });
  for (std::size_t c = 0; c < chunks; ++c) {
    chunkSlices_[c + 1] += chunkSlices_[c];
    chunkSlot_[c + 1] += chunkSlot_[c];
  }
  const std::size_t slices = chunkSlices_[chunks], slots = chunkSlot_[chunks];
  granuleSlice.assign(granules + 1, 0);
  for (std::size_t c = 0; c < chunks; ++c)
    granuleSlice[chunkBegin[c] / granule] = static_cast<uint32_t>(chunkSlices_[c]);
  granuleSlice[granules] = static_cast<uint32_t>(slices);
  sliceStart.resize(slices + 1);
  sliceStart[0] = 0;
  sliceRows.resize(slices * kLanes);
  sliceRowLen.resize(slices * kLanes);
  sliceRealRows.resize(slices);
  slotJ.resize(slots);
  slotK_.resize(slots);
  pairSlot.resize(list.pairCount());
  parallelFor(chunks, threads, [&](uint64_t c) {
    const uint64_t begin = chunkBegin[c];
    std::size_t slice = chunkSlices_[c];
    uint32_t q0 = static_cast<uint32_t>(chunkSlot_[c]);
    for (uint32_t first = 0; first < withPairs_[c]; first += kLanes, ++slice) {
      const uint32_t real = std::min(kLanes, withPairs_[c] - first);
      const uint32_t lead = byLength_[begin + first], width = length(lead);
      sliceRealRows[slice] = real;
      for (uint32_t l = 0; l < kLanes; ++l) {
        const uint32_t row = l < real ? byLength_[begin + first + l] : lead;
        const uint32_t len = l < real ? length(row) : 0;
        sliceRows[slice * kLanes + l] = row;
        sliceRowLen[slice * kLanes + l] = len;
        for (uint32_t col = 0; col < width; ++col) {
          const uint32_t q = q0 + col * kLanes + l;
          if (col < len) {
            const uint32_t k = offset[row] + col;
            slotJ[q] = list.pairJ[k];
            slotK_[q] = k;
            pairSlot[k] = q;
          } else {
            slotJ[q] = row;
            slotK_[q] = kPadding;
          }
        }
      }
      q0 += width * kLanes;
      sliceStart[slice + 1] = q0;
    }
  });
  // The incoming entries through the slots, element by element (any split of them will do).
  inSlot.resize(list.inPair.size());
  inSlotByCount.resize(list.inPairByCount.size());
  parallelFor(chunks, threads, [&](uint64_t c) {
    for (uint32_t e = list.inOffset[chunkBegin[c]]; e < list.inOffset[chunkBegin[c + 1]]; ++e) {
      inSlot[e] = pairSlot[list.inPair[e]];
      inSlotByCount[e] = pairSlot[list.inPairByCount[e]];
    }
  });
}

void PairSlices::load(const VerletList &list, const BondTable &bonds, int threads) {
  const std::size_t slots = slotCount();
  slotFs.resize(slots);
  slotB.resize(slots + 1);
  slotB[slots] = PairForce{};
  slotBondIntact.resize(slots);
  slotBondFn.resize(slots);
  slotBondFs.resize(slots);
  slotBondM.resize(slots);
  slotBondParams.resize(slots);
  parallelFor(chunkSlot_.size() - 1, threads, [&](uint64_t c) {
    for (std::size_t q = chunkSlot_[c]; q < chunkSlot_[c + 1]; ++q) {
      const uint32_t k = slotK_[q];
      const int32_t b = k == kPadding ? -1 : list.pairBond[k];
      const bool intact = b >= 0 && !bonds.hot[b].broken;
      slotFs[q] = k == kPadding ? 0.0 : list.pairFs[k];
      slotB[q] = k == kPadding ? PairForce{} : list.pairB[k];
      slotBondIntact[q] = intact;
      slotBondFn[q] = intact ? bonds.hot[b].fn : 0.0;
      slotBondFs[q] = intact ? bonds.hot[b].fs : 0.0;
      slotBondM[q] = intact ? bonds.hot[b].m : 0.0;
      slotBondParams[q] = intact ? bonds.hot[b].params : 0u; // b itself with paramsByBond
    }
  });
}

// A chunk's slots hold pairs of its own rows, each with its own bond: the chunks write
// disjoint entries of the list and the bond table.
void PairSlices::store(VerletList &list, BondTable &bonds, int threads) const {
  parallelFor(chunkSlot_.size() - 1, threads, [&](uint64_t c) {
    for (std::size_t q = chunkSlot_[c]; q < chunkSlot_[c + 1]; ++q) {
      const uint32_t k = slotK_[q];
      if (k == kPadding)
        continue;
      list.pairFs[k] = slotFs[q];
      list.pairB[k] = slotB[q];
      const int32_t b = list.pairBond[k];
      if (b < 0 || bonds.hot[b].broken)
        continue;
      BondState &bond = bonds.hot[b];
      bond.fn = slotBondFn[q];
      bond.fs = slotBondFs[q];
      bond.m = slotBondM[q];
      bond.broken = slotBondIntact[q] ? 0u : 1u;
    }
  });
}

} // namespace vbox
