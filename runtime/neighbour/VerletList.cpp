// Verlet list build (cell grid search, bonded pairs, walls, history merge) and history re-keying.
#include "neighbour/VerletList.h"

#include "engine/BondTable.h"
#include "engine/ParallelFor.h"
#include "particles/ParticleStore.h"
#include "particles/Walls.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace vbox {

namespace {

struct ChunkRows {
  std::vector<uint32_t> count, j, wallCount, wall;
  std::vector<double> fs, wallFs;
  std::vector<int32_t> bond;
};

// Distance from (px, py) to the segment and the signed side of the wall's left normal.
double segmentDistance(const WallSegment &w, double px, double py, double *side) {
  double rx = px - w.x1, ry = py - w.y1;
  double tau = std::clamp(rx * w.ex + ry * w.ey, 0.0, w.len);
  *side = -rx * w.ey + ry * w.ex;
  double dx = rx - tau * w.ex, dy = ry - tau * w.ey;
  return std::sqrt(dx * dx + dy * dy);
}

} // namespace

void VerletList::build(const ParticleStore &p, const Walls &walls, const BondTable &bonds,
                       double skin, uint64_t chunkSize, int threads) {
  const std::size_t n = p.size();
  double rMax = 0.0;
  for (double r : p.radius)
    rMax = std::max(rMax, r);
  grid_.build(p.x.data(), p.y.data(), n, 2.0 * rMax + skin);

  std::vector<uint32_t> bondStart(n + 1, 0);
  for (std::size_t b = 0; b < bonds.size(); ++b)
    if (!bonds.hot[b].broken)
      ++bondStart[bonds.cold[b].a + 1];
  for (std::size_t i = 1; i <= n; ++i)
    bondStart[i] += bondStart[i - 1];
  std::vector<uint32_t> bondOf(bondStart[n]);
  {
    std::vector<uint32_t> fill(bondStart.begin(), bondStart.end() - 1);
    for (std::size_t b = 0; b < bonds.size(); ++b)
      if (!bonds.hot[b].broken)
        bondOf[fill[bonds.cold[b].a]++] = static_cast<uint32_t>(b);
  }

  // The old lists, in the current indexing, supply the history.
  std::vector<uint32_t> oldOffset, oldJ, oldWallOffset, oldWall;
  std::vector<double> oldFs, oldWallFs;
  if (pairOffset.size() == n + 1) {
    oldOffset.swap(pairOffset);
    oldJ.swap(pairJ);
    oldFs.swap(pairFs);
  }
  if (wallOffset.size() == n + 1) {
    oldWallOffset.swap(wallOffset);
    oldWall.swap(wallIndex);
    oldWallFs.swap(wallFs);
  }
  const bool hasOld = !oldOffset.empty(), hasOldWall = !oldWallOffset.empty();
  const std::vector<WallSegment> &segs = walls.segments();

  uint64_t nChunks = (n + chunkSize - 1) / chunkSize;
  std::vector<ChunkRows> rows(nChunks);
  parallelFor(nChunks, threads, [&](uint64_t c) {
    ChunkRows &out = rows[c];
    std::size_t begin = c * chunkSize, end = std::min<std::size_t>(n, begin + chunkSize);
    out.count.reserve(end - begin);
    out.wallCount.reserve(end - begin);
    out.j.reserve(8 * (end - begin));
    out.fs.reserve(8 * (end - begin));
    out.bond.reserve(8 * (end - begin));
    std::vector<std::pair<uint32_t, int32_t>> cand;
    const double *px = p.x.data(), *py = p.y.data(), *pr = p.radius.data();
    for (std::size_t i = begin; i < end; ++i) {
      cand.clear();
      double xi = px[i], yi = py[i], ri = pr[i];
      int64_t cx = grid_.cellX(xi), cy = grid_.cellY(yi);
      int64_t gx0 = std::max<int64_t>(0, cx - 1), gx1 = std::min(grid_.nx() - 1, cx + 1);
      for (int64_t gy = std::max<int64_t>(0, cy - 1); gy <= std::min(grid_.ny() - 1, cy + 1); ++gy) {
        // The three cells of a grid row are adjacent in the grid's item array: one range.
        // Branch-free append (write always, advance for a neighbour): the test is a coin
        // flip for the branch predictor.
        const uint32_t *it = grid_.begin(gx0, gy), *e = grid_.end(gx1, gy);
        std::size_t found = cand.size();
        cand.resize(found + static_cast<std::size_t>(e - it));
        for (; it != e; ++it) {
          uint32_t j = *it;
          double dx = px[j] - xi, dy = py[j] - yi, cut = ri + pr[j] + skin;
          cand[found] = {j, -1};
          found += (j > i) & (dx * dx + dy * dy < cut * cut);
        }
        cand.resize(found);
      }
      for (uint32_t q = bondStart[i]; q < bondStart[i + 1]; ++q)
        cand.emplace_back(bonds.cold[bondOf[q]].b, static_cast<int32_t>(bondOf[q]));
      // Sort by partner; a bonded duplicate (bond index >= 0) sorts after its plain twin.
      // Insertion sort: rows are short and, with Morton-ordered cells, nearly sorted.
      for (std::size_t q = 1; q < cand.size(); ++q)
        for (std::size_t r = q; r > 0 && cand[r] < cand[r - 1]; --r)
          std::swap(cand[r], cand[r - 1]);
      uint32_t o = hasOld ? oldOffset[i] : 0, oEnd = hasOld ? oldOffset[i + 1] : 0;
      uint32_t count = 0;
      for (std::size_t q = 0; q < cand.size(); ++q) {
        if (q + 1 < cand.size() && cand[q + 1].first == cand[q].first)
          continue;
        uint32_t j = cand[q].first;
        while (o < oEnd && oldJ[o] < j)
          ++o;
        out.j.push_back(j);
        out.bond.push_back(cand[q].second);
        out.fs.push_back(o < oEnd && oldJ[o] == j ? oldFs[o] : 0.0);
        ++count;
      }
      out.count.push_back(count);

      uint32_t wo = hasOldWall ? oldWallOffset[i] : 0, woEnd = hasOldWall ? oldWallOffset[i + 1] : 0;
      uint32_t wallCount = 0;
      for (std::size_t w = 0; w < segs.size(); ++w) {
        double side;
        double dist = segmentDistance(segs[w], xi, yi, &side);
        if (dist >= ri + skin || side <= -skin)
          continue;
        while (wo < woEnd && oldWall[wo] < w)
          ++wo;
        out.wall.push_back(static_cast<uint32_t>(w));
        out.wallFs.push_back(wo < woEnd && oldWall[wo] == w ? oldWallFs[wo] : 0.0);
        ++wallCount;
      }
      out.wallCount.push_back(wallCount);
    }
  });

  // Concatenate the chunks: offsets by a prefix over chunks, copies in parallel.
  std::vector<std::size_t> pairBase(nChunks + 1, 0), wallBase(nChunks + 1, 0);
  for (uint64_t c = 0; c < nChunks; ++c) {
    pairBase[c + 1] = pairBase[c] + rows[c].j.size();
    wallBase[c + 1] = wallBase[c] + rows[c].wall.size();
  }
  const std::size_t nPairs = pairBase[nChunks], nWall = wallBase[nChunks];
  pairOffset.resize(n + 1);
  wallOffset.resize(n + 1);
  pairOffset[0] = wallOffset[0] = 0;
  pairJ.resize(nPairs);
  pairFs.resize(nPairs);
  pairBond.resize(nPairs);
  wallIndex.resize(nWall);
  wallFs.resize(nWall);
  parallelFor(nChunks, threads, [&](uint64_t c) {
    const ChunkRows &r = rows[c];
    std::size_t i = c * chunkSize;
    uint32_t po = static_cast<uint32_t>(pairBase[c]), wo = static_cast<uint32_t>(wallBase[c]);
    for (std::size_t q = 0; q < r.count.size(); ++q, ++i) {
      po += r.count[q];
      wo += r.wallCount[q];
      pairOffset[i + 1] = po;
      wallOffset[i + 1] = wo;
    }
    std::copy(r.j.begin(), r.j.end(), pairJ.begin() + pairBase[c]);
    std::copy(r.fs.begin(), r.fs.end(), pairFs.begin() + pairBase[c]);
    std::copy(r.bond.begin(), r.bond.end(), pairBond.begin() + pairBase[c]);
    std::copy(r.wall.begin(), r.wall.end(), wallIndex.begin() + wallBase[c]);
    std::copy(r.wallFs.begin(), r.wallFs.end(), wallFs.begin() + wallBase[c]);
  });

  finishLists(n, threads);
  x0 = p.x;
  y0 = p.y;
  ++builds_;
}

// The per-pair force arrays and the incoming transpose (pairs with pairJ == j, ascending k),
// in parallel: the rows are cut into `runs` contiguous runs; each run counts its partners
// privately, a scan over j turns the counts into each run's first slot per j, and each run
// scatters its pairs in order. The slots come out in ascending k for any number of runs, so
// the transpose does not depend on the thread count. The owners pairI and inOwner follow
// from the offsets.
void VerletList::finishLists(std::size_t n, int threads) {
  const std::size_t nPairs = pairJ.size(), nWall = wallIndex.size();
  for (std::vector<double> *a : {&pairFx, &pairFy, &pairMb})
    a->resize(nPairs);
  for (std::vector<double> *a : {&wallFx, &wallFy, &wallM})
    a->resize(nWall);
  inPair.resize(nPairs);
  inOwner.resize(nPairs);
  pairI.resize(nPairs);
  inOffset.resize(n + 1);
  inOffset[0] = 0;
  const std::size_t runs = std::clamp<std::size_t>(
      static_cast<std::size_t>(threads > 0 ? threads : defaultThreadCount()), 1,
      std::max<std::size_t>(n, 1));
  auto first = [&](std::size_t r) { return n * r / runs; };
  std::vector<std::vector<uint32_t>> slot(runs);
  std::vector<uint32_t> runTotal(runs + 1, 0);
  parallelFor(runs, threads, [&](uint64_t r) {
    std::size_t b = first(r), e = first(r + 1);
    std::fill(pairFx.begin() + pairOffset[b], pairFx.begin() + pairOffset[e], 0.0);
    std::fill(pairFy.begin() + pairOffset[b], pairFy.begin() + pairOffset[e], 0.0);
    std::fill(pairMb.begin() + pairOffset[b], pairMb.begin() + pairOffset[e], 0.0);
    std::fill(wallFx.begin() + wallOffset[b], wallFx.begin() + wallOffset[e], 0.0);
    std::fill(wallFy.begin() + wallOffset[b], wallFy.begin() + wallOffset[e], 0.0);
    std::fill(wallM.begin() + wallOffset[b], wallM.begin() + wallOffset[e], 0.0);
    for (std::size_t i = b; i < e; ++i)
      std::fill(pairI.begin() + pairOffset[i], pairI.begin() + pairOffset[i + 1],
                static_cast<uint32_t>(i));
    std::vector<uint32_t> &count = slot[r];
    count.assign(n, 0);
    for (uint32_t k = pairOffset[b]; k < pairOffset[e]; ++k)
      ++count[pairJ[k]];
  });
  // Scan over j, itself split into the same runs: totals per j-range, then the slots.
  parallelFor(runs, threads, [&](uint64_t q) {
    uint32_t sum = 0;
    for (std::size_t j = first(q); j < first(q + 1); ++j)
      for (std::size_t r = 0; r < runs; ++r)
        sum += slot[r][j];
    runTotal[q + 1] = sum;
  });
  for (std::size_t q = 0; q < runs; ++q)
    runTotal[q + 1] += runTotal[q];
  parallelFor(runs, threads, [&](uint64_t q) {
    uint32_t next = runTotal[q];
    for (std::size_t j = first(q); j < first(q + 1); ++j) {
      for (std::size_t r = 0; r < runs; ++r) {
        uint32_t c = slot[r][j];
        slot[r][j] = next;
        next += c;
      }
      inOffset[j + 1] = next;
    }
  });
  parallelFor(runs, threads, [&](uint64_t q) {
    for (std::size_t j = first(q); j < first(q + 1); ++j)
      std::fill(inOwner.begin() + inOffset[j], inOwner.begin() + inOffset[j + 1],
                static_cast<uint32_t>(j));
  });
  parallelFor(runs, threads, [&](uint64_t r) {
    std::vector<uint32_t> &next = slot[r];
    for (uint32_t k = pairOffset[first(r)]; k < pairOffset[first(r + 1)]; ++k)
      inPair[next[pairJ[k]]++] = k;
  });
}

bool VerletList::completeRestore(std::size_t n, std::size_t nBonds, std::size_t nWalls,
                                 uint64_t builds) {
  auto rowsOk = [n](const std::vector<uint32_t> &offset, std::size_t entries) {
    if (offset.size() != n + 1 || offset[0] != 0 || offset[n] != entries)
      return false;
    for (std::size_t i = 0; i < n; ++i)
      if (offset[i] > offset[i + 1])
        return false;
    return true;
  };
  bool ok = rowsOk(pairOffset, pairJ.size()) && pairFs.size() == pairJ.size() &&
            pairBond.size() == pairJ.size() && rowsOk(wallOffset, wallIndex.size()) &&
            wallFs.size() == wallIndex.size() && x0.size() == n && y0.size() == n;
  for (std::size_t i = 0; ok && i < n; ++i)
    for (uint32_t k = pairOffset[i]; ok && k < pairOffset[i + 1]; ++k)
      ok = pairJ[k] > i && pairJ[k] < n && (k == pairOffset[i] || pairJ[k] > pairJ[k - 1]) &&
           pairBond[k] >= -1 && pairBond[k] < static_cast<int64_t>(nBonds);
  for (std::size_t e = 0; ok && e < wallIndex.size(); ++e)
    ok = wallIndex[e] < nWalls;
  if (!ok) {
    clear();
    return false;
  }
  // The last step's forces, when saved, survive (HIST of a wall's force at the restored step).
  std::vector<double> *forces[] = {&pairFx, &pairFy, &pairMb, &wallFx, &wallFy, &wallM};
  std::vector<double> saved[6];
  for (int k = 0; k < 6; ++k)
    saved[k] = std::move(*forces[k]);
  finishLists(n, 1);
  for (int k = 0; k < 6; ++k)
    if (saved[k].size() == forces[k]->size())
      *forces[k] = std::move(saved[k]);
  builds_ = builds;
  return true;
}

void VerletList::remap(const std::vector<int64_t> &oldToNew, std::size_t newCount) {
  std::vector<std::tuple<uint32_t, uint32_t, double>> pairs, wallEntries;
  if (!pairOffset.empty())
    for (std::size_t i = 0; i + 1 < pairOffset.size(); ++i)
      for (uint32_t k = pairOffset[i]; k < pairOffset[i + 1]; ++k) {
        int64_t a = oldToNew[i], b = oldToNew[pairJ[k]];
        if (a < 0 || b < 0 || pairFs[k] == 0.0)
          continue;
        pairs.emplace_back(static_cast<uint32_t>(std::min(a, b)),
                           static_cast<uint32_t>(std::max(a, b)), pairFs[k]);
      }
  if (!wallOffset.empty())
    for (std::size_t i = 0; i + 1 < wallOffset.size(); ++i)
      for (uint32_t e = wallOffset[i]; e < wallOffset[i + 1]; ++e)
        if (oldToNew[i] >= 0 && wallFs[e] != 0.0)
          wallEntries.emplace_back(static_cast<uint32_t>(oldToNew[i]), wallIndex[e], wallFs[e]);
  std::sort(pairs.begin(), pairs.end());
  std::sort(wallEntries.begin(), wallEntries.end());
  auto toCsr = [newCount](const auto &entries, std::vector<uint32_t> &offset,
                          std::vector<uint32_t> &partner, std::vector<double> &fs) {
    offset.assign(newCount + 1, 0);
    partner.clear();
    fs.clear();
    for (const auto &[a, b, f] : entries) {
      ++offset[a + 1];
      partner.push_back(b);
      fs.push_back(f);
    }
    for (std::size_t i = 1; i <= newCount; ++i)
      offset[i] += offset[i - 1];
  };
  toCsr(pairs, pairOffset, pairJ, pairFs);
  toCsr(wallEntries, wallOffset, wallIndex, wallFs);
}

void VerletList::clear() {
  pairOffset.clear();
  wallOffset.clear();
  pairJ.clear();
  pairFs.clear();
  wallIndex.clear();
  wallFs.clear();
}

} // namespace vbox
