// Verlet list build (cell grid search, bonded pairs, walls, history merge) and history re-keying.
#include "neighbour/VerletList.h"

#include "engine/BondTable.h"
#include "engine/ParallelFor.h"
#include "particles/ParticleStore.h"
#include "particles/Walls.h"

#include <algorithm>
#include <cmath>

namespace vbox {

namespace {

// Squared distance from (px, py) to the segment and the signed side of the wall's left normal.
double segmentDistance2(const WallSegment &w, double px, double py, double *side) {
  double rx = px - w.x1, ry = py - w.y1;
  double tau = std::clamp(rx * w.ex + ry * w.ey, 0.0, w.len);
  *side = -rx * w.ey + ry * w.ex;
  double dx = rx - tau * w.ex, dy = ry - tau * w.ey;
  return dx * dx + dy * dy;
}

// The squared distance from a wall beyond which a particle of reach R + skin is rejected
// without the square root of the test sqrt(d2) < reach: a margin far above the rounding.
// The chunk's prefilter and the wall loop must take the same bound.
double wallRejectDistance2(double reach) { return reach * reach * (1.0 + 1e-9); }

// Sort a short, nearly sorted row of partners (insertion sort).
void sortPartners(uint32_t *v, std::size_t count) {
  for (std::size_t q = 1; q < count; ++q) {
    uint32_t x = v[q];
    std::size_t r = q;
    for (; r > 0 && v[r - 1] > x; --r)
      v[r] = v[r - 1];
    v[r] = x;
  }
}

// The grid items a particle's search visits: up to three rows of three adjacent cells, each
// row one range [first, last) of the grid's item array.
struct RowRanges {
  std::size_t first[3], last[3];
  int count = 0;
};

// Append to `near` the particles j > i among the items of `rows` (coordinates in item order)
// whose centres lie closer to i's than R_i + R_j + skin; returns their count. Branch-free
// append (write always, advance for a neighbour): the test is a coin flip for the branch
// predictor. One call for all rows (a call per row cost its argument set-up three times).
__attribute__((noinline)) std::size_t collectNear(const uint32_t *__restrict id, const double *__restrict cx,
                        const double *__restrict cy, const double *__restrict cr,
                        const RowRanges &rows, uint32_t i, double xi, double yi, double ri,
                        double skin, uint32_t *__restrict near) {
  std::size_t found = 0;
  for (int r = 0; r < rows.count; ++r)
    for (std::size_t q = rows.first[r]; q < rows.last[r]; ++q) {
      double dx = cx[q] - xi, dy = cy[q] - yi, cut = ri + cr[q] + skin;
      near[found] = id[q];
      found += (id[q] > i) & (dx * dx + dy * dy < cut * cut);
    }
  return found;
}

} // namespace

void VerletList::build(const ParticleStore &p, const Walls &walls, const BondTable &bonds,
                       double skin, uint64_t chunkSize, int threads) {
  const std::size_t n = p.size();
  double rMax = 0.0;
  for (double r : p.radius)
    rMax = std::max(rMax, r);
  grid_.build(p.x.data(), p.y.data(), n, 2.0 * rMax + skin);
  // The search reads the candidates' coordinates in the grid's item order: one stream.
  Scratch &s = scratch_;
  const std::vector<uint32_t> &items = grid_.items();
  s.cellX.resize(n);
  s.cellY.resize(n);
  s.cellR.resize(n);
  for (std::size_t q = 0; q < n; ++q) {
    s.cellX[q] = p.x[items[q]];
    s.cellY[q] = p.y[items[q]];
    s.cellR[q] = p.radius[items[q]];
  }

  // The old lists, in the current indexing, supply the history; the new ones reuse the
  // buffers of the build before.
  pairOffset.swap(s.oldOffset);
  pairJ.swap(s.oldJ);
  pairFs.swap(s.oldFs);
  wallOffset.swap(s.oldWallOffset);
  wallIndex.swap(s.oldWall);
  wallFs.swap(s.oldWallFs);
  const bool hasOld = s.oldOffset.size() == n + 1, hasOldWall = s.oldWallOffset.size() == n + 1;
  const std::vector<WallSegment> &segs = walls.segments();

  const double wallMargin = 2.0 * (rMax + skin);
  uint64_t nChunks = (n + chunkSize - 1) / chunkSize;
  s.rows.resize(nChunks);
  const BondState *bondHot = bonds.hot.data();
  const BondCold *bondCold = bonds.cold.data();
  const std::size_t nBonds = bonds.size();
  parallelFor(nChunks, threads, [&](uint64_t c) {
    Scratch::ChunkRows &out = s.rows[c];
    std::size_t begin = c * chunkSize, end = std::min<std::size_t>(n, begin + chunkSize);
    for (std::vector<uint32_t> *v : {&out.count, &out.j, &out.wallCount, &out.wall})
      v->clear();
    out.fs.clear();
    out.wallFs.clear();
    out.bond.clear();
    const double *px = p.x.data(), *py = p.y.data(), *pr = p.radius.data();
    const uint32_t *oldOffset = s.oldOffset.data(), *oldJ = s.oldJ.data();
    const double *oldFs = s.oldFs.data();
    // The walls that can reach the chunk: its particles' box against each wall's box, with
    // a margin of twice the largest reach (far above any rounding of the distances). A chunk
    // with a non-finite coordinate or radius tests every wall, as each particle would.
    out.walls.clear();
    double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    bool finite = std::isfinite(wallMargin);
    for (std::size_t i = begin; i < end; ++i) {
      xlo = std::min(xlo, px[i]);
      xhi = std::max(xhi, px[i]);
      ylo = std::min(ylo, py[i]);
      yhi = std::max(yhi, py[i]);
      finite &= std::isfinite(px[i]) & std::isfinite(py[i]) & std::isfinite(pr[i]);
    }
    for (uint32_t w = 0; w < segs.size(); ++w) {
      const WallSegment &g = segs[w];
      if (!finite || (std::min(g.x1, g.x2) - wallMargin <= xhi && std::max(g.x1, g.x2) + wallMargin >= xlo &&
                      std::min(g.y1, g.y2) - wallMargin <= yhi && std::max(g.y1, g.y2) + wallMargin >= ylo))
        out.walls.push_back(w);
    }
    // Which particles any of those walls may reach: the first test of the wall loop below
    // (the same squared distance against the same bound), in loops without branches. The
    // others skip the loop, in which every wall would fail that test.
    out.nearWall.assign(end - begin, 0u);
    uint32_t *nearWall = out.nearWall.data();
    for (uint32_t w : out.walls)
      for (std::size_t i = begin; i < end; ++i) {
        double side, reach = pr[i] + skin;
        double d2 = segmentDistance2(segs[w], px[i], py[i], &side);
        nearWall[i - begin] |= !(d2 > wallRejectDistance2(reach));
      }
    // The bonds of the chunk's rows are one range of the table (sorted by (a, b)): the rows
    // walk it, each taking its intact bonds, partners ascending.
    std::size_t bq = std::partition_point(bondCold, bondCold + nBonds,
                                          [begin](const BondCold &b) { return b.a < begin; }) -
                     bondCold;
    for (std::size_t i = begin; i < end; ++i) {
      double xi = px[i], yi = py[i], ri = pr[i];
      int64_t cx = grid_.pointCellX(i), cy = grid_.pointCellY(i);
      int64_t gx0 = std::max<int64_t>(0, cx - 1), gx1 = std::min(grid_.nx() - 1, cx + 1);
      int64_t gy0 = std::max<int64_t>(0, cy - 1), gy1 = std::min(grid_.ny() - 1, cy + 1);
      // The three cells of a grid row are adjacent in the grid's item array: one range.
      RowRanges rows;
      std::size_t span = 0;
      for (int64_t gy = gy0; gy <= gy1; ++gy, ++rows.count) {
        rows.first[rows.count] = grid_.first(gx0, gy);
        rows.last[rows.count] = grid_.first(gx1 + 1, gy);
        span += rows.last[rows.count] - rows.first[rows.count];
      }
      if (out.near.size() < span)
        out.near.resize(span);
      uint32_t *near = out.near.data();
      std::size_t found = collectNear(items.data(), s.cellX.data(), s.cellY.data(),
                                      s.cellR.data(), rows, static_cast<uint32_t>(i), xi, yi,
                                      ri, skin, near);
      sortPartners(near, found);

      // Merge the neighbours with the bonded partners (both ascending); a bonded neighbour
      // is one entry with its bond. The old row supplies each pair's history.
      std::size_t bEnd = bq;
      while (bEnd < nBonds && bondCold[bEnd].a == i)
        ++bEnd;
      auto skipBroken = [&] {
        while (bq < bEnd && bondHot[bq].broken)
          ++bq;
      };
      skipBroken();
      uint32_t q = 0;
      uint32_t o = hasOld ? oldOffset[i] : 0, oEnd = hasOld ? oldOffset[i + 1] : 0;
      uint32_t count = 0;
      while (q < found || bq < bEnd) {
        uint32_t j;
        int32_t bond = -1;
        if (bq < bEnd && (q == found || bondCold[bq].b <= near[q])) {
          j = bondCold[bq].b;
          bond = static_cast<int32_t>(bq++);
          skipBroken();
          q += q < found && near[q] == j;
        } else {
          j = near[q++];
        }
        while (o < oEnd && oldJ[o] < j)
          ++o;
        out.j.push_back(j);
        out.bond.push_back(bond);
        out.fs.push_back(o < oEnd && oldJ[o] == j ? oldFs[o] : 0.0);
        ++count;
      }
      out.count.push_back(count);

      uint32_t wo = hasOldWall ? s.oldWallOffset[i] : 0, woEnd = hasOldWall ? s.oldWallOffset[i + 1] : 0;
      uint32_t wallCount = 0;
      const double reach = ri + skin;
      // A candidate is within reach of the wall: sqrt(d2) < reach; the squared test rejects
      // the far walls without the square root.
      const double farAway = wallRejectDistance2(reach);
      if (nearWall[i - begin])
        for (uint32_t w : out.walls) {
          double side;
          double d2 = segmentDistance2(segs[w], xi, yi, &side);
          if (d2 > farAway || side <= -skin || std::sqrt(d2) >= reach)
            continue;
          while (wo < woEnd && s.oldWall[wo] < w)
            ++wo;
          out.wall.push_back(w);
          out.wallFs.push_back(wo < woEnd && s.oldWall[wo] == w ? s.oldWallFs[wo] : 0.0);
          ++wallCount;
        }
      out.wallCount.push_back(wallCount);
    }
  });

  // Concatenate the chunks: offsets by a prefix over chunks, copies in parallel.
  std::vector<std::size_t> pairBase(nChunks + 1, 0), wallBase(nChunks + 1, 0);
  for (uint64_t c = 0; c < nChunks; ++c) {
    pairBase[c + 1] = pairBase[c] + s.rows[c].j.size();
    wallBase[c + 1] = wallBase[c] + s.rows[c].wall.size();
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
    const Scratch::ChunkRows &r = s.rows[c];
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
// the transpose does not depend on the thread count. The owners pairI and wallI follow from
// the offsets, the gather order (inByCount, inCountStart) from inOffset.
void VerletList::finishLists(std::size_t n, int threads) {
  const std::size_t nPairs = pairJ.size(), nWall = wallIndex.size();
  pairB.resize(nPairs + 1);
  pairB[nPairs] = PairForce{};
  for (std::vector<double> *a : {&wallFx, &wallFy, &wallM})
    a->resize(nWall);
  inPair.resize(nPairs);
  pairI.resize(nPairs);
  wallI.resize(nWall);
  inOffset.resize(n + 1);
  inOffset[0] = 0;
  const std::size_t runs = std::clamp<std::size_t>(
      static_cast<std::size_t>(threads > 0 ? threads : defaultThreadCount()), 1,
      std::max<std::size_t>(n, 1));
  auto first = [&](std::size_t r) { return n * r / runs; };
  std::vector<std::vector<uint32_t>> &slot = scratch_.slot;
  slot.resize(runs);
  std::vector<uint32_t> runTotal(runs + 1, 0);
  parallelFor(runs, threads, [&](uint64_t r) {
    std::size_t b = first(r), e = first(r + 1);
    std::fill(pairB.begin() + pairOffset[b], pairB.begin() + pairOffset[e], PairForce{});
    std::fill(wallFx.begin() + wallOffset[b], wallFx.begin() + wallOffset[e], 0.0);
    std::fill(wallFy.begin() + wallOffset[b], wallFy.begin() + wallOffset[e], 0.0);
    std::fill(wallM.begin() + wallOffset[b], wallM.begin() + wallOffset[e], 0.0);
    for (std::size_t i = b; i < e; ++i) {
      std::fill(pairI.begin() + pairOffset[i], pairI.begin() + pairOffset[i + 1],
                static_cast<uint32_t>(i));
      std::fill(wallI.begin() + wallOffset[i], wallI.begin() + wallOffset[i + 1],
                static_cast<uint32_t>(i));
    }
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
  // The gather order: a counting sort of each block's particles by incoming count, in the
  // scatter's loop (the run whose particles the block starts in), once inOffset is complete.
  constexpr std::size_t kBlock = VBOX_GATHER_BLOCK, kBuckets = VBOX_GATHER_BUCKETS;
  inByCount.resize(n);
  inCountStart.resize((n + kBlock - 1) / kBlock * (kBuckets + 1));
  auto sortBlock = [&](std::size_t b) {
    std::size_t begin = b * kBlock, end = std::min(n, begin + kBlock);
    auto bucketOf = [&](std::size_t j) {
      return std::min<std::size_t>(inOffset[j + 1] - inOffset[j], kBuckets - 1);
    };
    uint32_t *start = inCountStart.data() + b * (kBuckets + 1);
    std::fill(start, start + kBuckets + 1, 0u);
    for (std::size_t j = begin; j < end; ++j)
      ++start[bucketOf(j) + 1];
    start[0] = static_cast<uint32_t>(begin);
    for (std::size_t c = 1; c <= kBuckets; ++c)
      start[c] += start[c - 1];
    uint32_t next[kBuckets];
    std::copy(start, start + kBuckets, next);
    for (std::size_t j = begin; j < end; ++j)
      inByCount[next[bucketOf(j)]++] = static_cast<uint32_t>(j);
  };
  parallelFor(runs, threads, [&](uint64_t r) {
    std::vector<uint32_t> &next = slot[r];
    for (uint32_t k = pairOffset[first(r)]; k < pairOffset[first(r + 1)]; ++k)
      inPair[next[pairJ[k]]++] = k;
    for (std::size_t b = (first(r) + kBlock - 1) / kBlock; b * kBlock < first(r + 1); ++b)
      sortBlock(b);
  });
  // Each block's entries in the gather order, once every run has scattered its pairs (a
  // block's partners j receive pairs from rows of any run).
  inPairByCount.resize(nPairs);
  parallelFor(runs, threads, [&](uint64_t r) {
    for (std::size_t b = (first(r) + kBlock - 1) / kBlock; b * kBlock < first(r + 1); ++b) {
      std::size_t begin = b * kBlock, end = std::min(n, begin + kBlock);
      uint32_t *out = inPairByCount.data() + inOffset[begin];
      for (std::size_t t = begin; t < end; ++t) {
        uint32_t j = inByCount[t];
        out = std::copy(inPair.begin() + inOffset[j], inPair.begin() + inOffset[j + 1], out);
      }
    }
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
  std::vector<PairForce> savedPairs = std::move(pairB);
  std::vector<double> *forces[] = {&wallFx, &wallFy, &wallM};
  std::vector<double> saved[3];
  for (int k = 0; k < 3; ++k)
    saved[k] = std::move(*forces[k]);
  finishLists(n, 1);
  if (savedPairs.size() == pairB.size())
    pairB = std::move(savedPairs);
  for (int k = 0; k < 3; ++k)
    if (saved[k].size() == forces[k]->size())
      *forces[k] = std::move(saved[k]);
  builds_ = builds;
  return true;
}

namespace {

// `entries` (no (row, partner) twice) as CSR rows of `rows` rows, partners ascending: a
// counting sort by row, then each row sorted (rows are short: insertion sort).
void entriesToRows(std::size_t rows, const std::vector<HistoryEntry> &entries,
                   std::vector<uint32_t> &offset, std::vector<uint32_t> &partner,
                   std::vector<double> &fs) {
  offset.assign(rows + 1, 0);
  for (const HistoryEntry &e : entries)
    ++offset[e.row + 1];
  for (std::size_t i = 1; i <= rows; ++i)
    offset[i] += offset[i - 1];
  partner.resize(entries.size());
  fs.resize(entries.size());
  // offset[row] serves as the row's fill position and ends at the next row's start.
  for (const HistoryEntry &e : entries) {
    partner[offset[e.row]] = e.partner;
    fs[offset[e.row]++] = e.fs;
  }
  for (std::size_t i = rows; i > 0; --i)
    offset[i] = offset[i - 1];
  offset[0] = 0;
  for (std::size_t i = 0; i < rows; ++i)
    for (uint32_t q = offset[i] + 1; q < offset[i + 1]; ++q) {
      const uint32_t j = partner[q];
      const double f = fs[q];
      uint32_t r = q;
      for (; r > offset[i] && partner[r - 1] > j; --r) {
        partner[r] = partner[r - 1];
        fs[r] = fs[r - 1];
      }
      partner[r] = j;
      fs[r] = f;
    }
}

} // namespace

void VerletList::remap(const std::vector<int64_t> &oldToNew, std::size_t newCount) {
  std::vector<HistoryEntry> &entries = scratch_.history;
  entries.clear();
  if (!pairOffset.empty())
    for (std::size_t i = 0; i + 1 < pairOffset.size(); ++i)
      for (uint32_t k = pairOffset[i]; k < pairOffset[i + 1]; ++k) {
        int64_t a = oldToNew[i], b = oldToNew[pairJ[k]];
        if (a < 0 || b < 0 || pairFs[k] == 0.0)
          continue;
        entries.push_back({static_cast<uint32_t>(std::min(a, b)),
                           static_cast<uint32_t>(std::max(a, b)), pairFs[k]});
      }
  entriesToRows(newCount, entries, pairOffset, pairJ, pairFs);
  entries.clear();
  if (!wallOffset.empty())
    for (std::size_t i = 0; i + 1 < wallOffset.size(); ++i)
      for (uint32_t e = wallOffset[i]; e < wallOffset[i + 1]; ++e)
        if (oldToNew[i] >= 0 && wallFs[e] != 0.0)
          entries.push_back({static_cast<uint32_t>(oldToNew[i]), wallIndex[e], wallFs[e]});
  entriesToRows(newCount, entries, wallOffset, wallIndex, wallFs);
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
