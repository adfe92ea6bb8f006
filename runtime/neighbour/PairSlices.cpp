// The sliced half list (PairSlices.h): its build by a counting sort per chunk, about one pass
// over the entries, and the working copy's load and store.
#include "neighbour/PairSlices.h"

#include "engine/BondTable.h"
#include "engine/ParallelFor.h"
#include "neighbour/VerletList.h"

#include <algorithm>
#include <cassert>

namespace vbox {

void PairSlices::build(const VerletList &list, const std::vector<uint64_t> &chunkBegin,
                       uint64_t granule) {
  const std::vector<uint32_t> &offset = list.pairOffset;
  const std::size_t n = offset.size() - 1, granules = (n + granule - 1) / granule;
  granuleSlice.assign(granules + 1, 0);
  sliceStart.assign(1, 0);
  sliceRows.clear();
  sliceRowLen.clear();
  sliceRealRows.clear();
  slotJ.clear();
  slotK_.clear();
  pairSlot.resize(list.pairCount());
  chunkSlot_.clear();
  for (std::size_t c = 0; c + 1 < chunkBegin.size(); ++c) {
    const uint64_t begin = chunkBegin[c], end = chunkBegin[c + 1];
    chunkSlot_.push_back(sliceStart.back());
    assert(begin % granule == 0 && "kernel chunks start at multiples of the granule");
    granuleSlice[begin / granule] = static_cast<uint32_t>(sliceRealRows.size());
    // Counting sort of the rows with pairs by length, longest first; stable.
    uint32_t longest = 0;
    for (uint64_t i = begin; i < end; ++i)
      longest = std::max(longest, offset[i + 1] - offset[i]);
    count_.assign(longest + 2, 0);
    for (uint64_t i = begin; i < end; ++i)
      ++count_[longest - (offset[i + 1] - offset[i])];
    // count_[r]: rows of length longest - r; their first position once scanned.
    uint32_t next = 0;
    for (uint32_t r = 0; r <= longest; ++r) {
      const uint32_t rows = count_[r];
      count_[r] = next;
      next += rows;
    }
    const uint32_t withPairs = count_[longest]; // the rows of length 0 come last
    byLength_.resize(next);
    for (uint64_t i = begin; i < end; ++i)
      byLength_[count_[longest - (offset[i + 1] - offset[i])]++] = static_cast<uint32_t>(i);
    for (uint32_t first = 0; first < withPairs; first += kLanes) {
      const uint32_t real = std::min(kLanes, withPairs - first);
      const uint32_t lead = byLength_[first], width = offset[lead + 1] - offset[lead];
      const uint32_t q0 = sliceStart.back();
      sliceRealRows.push_back(real);
      slotJ.resize(q0 + width * kLanes);
      slotK_.resize(q0 + width * kLanes);
      for (uint32_t l = 0; l < kLanes; ++l) {
        const uint32_t row = l < real ? byLength_[first + l] : lead;
        const uint32_t len = l < real ? offset[row + 1] - offset[row] : 0;
        sliceRows.push_back(row);
        sliceRowLen.push_back(len);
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
      sliceStart.push_back(q0 + width * kLanes);
    }
  }
  granuleSlice[granules] = static_cast<uint32_t>(sliceRealRows.size());
  chunkSlot_.push_back(sliceStart.back());
  inSlot.resize(list.inPair.size());
  for (std::size_t e = 0; e < inSlot.size(); ++e)
    inSlot[e] = pairSlot[list.inPair[e]];
  inSlotByCount.resize(list.inPairByCount.size());
  for (std::size_t e = 0; e < inSlotByCount.size(); ++e)
    inSlotByCount[e] = pairSlot[list.inPairByCount[e]];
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
