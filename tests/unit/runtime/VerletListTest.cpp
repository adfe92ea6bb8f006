// VerletList: pairs within the skin, bonded pairs at any distance, the incoming transpose, and
// shear history that follows its pair through rebuilds and particle reordering.
#include "engine/BondTable.h"
#include "neighbour/VerletList.h"
#include "particles/ParticleStore.h"
#include "particles/Walls.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace vbox {
namespace {

double historyOf(const VerletList &l, uint32_t i, uint32_t j) {
  for (uint32_t k = l.pairOffset[i]; k < l.pairOffset[i + 1]; ++k)
    if (l.pairJ[k] == j)
      return l.pairFs[k];
  return -1.0;
}

TEST(VerletList, PairsBondsAndTranspose) {
  ParticleStore p;
  Material m;
  m.density = 1.0;
  p.add(0.0, 0.0, 0.5, m, -1, true);  // 0
  p.add(1.05, 0.0, 0.5, m, -1, true); // 1: within the skin of 0
  p.add(5.0, 0.0, 0.5, m, -1, true);  // 2: far, but bonded to 0
  p.add(2.1, 0.0, 0.5, m, -1, true);  // 3: within the skin of 1
  Walls walls;
  BondTable bonds;
  bonds.append(0, 2, VBOX_BOND_ELASTIC);
  VerletList l;
  l.build(p, walls, bonds, 0.1, 2, 2);
  ASSERT_EQ(l.pairCount(), 3u);
  EXPECT_EQ(l.pairJ[0], 1u);
  EXPECT_EQ(l.pairJ[1], 2u);
  EXPECT_EQ(l.pairBond[1], 0);
  EXPECT_EQ(l.pairBond[0], -1);
  EXPECT_EQ(l.pairJ[2], 3u); // row 1
  EXPECT_EQ(l.inOffset[4] - l.inOffset[3], 1u);
  EXPECT_EQ(l.inPair[l.inOffset[3]], 2u);
}

TEST(VerletList, HistorySurvivesRebuildAndReorder) {
  ParticleStore p;
  Material m;
  m.density = 1.0;
  for (int k = 0; k < 4; ++k)
    p.add(0.95 * k, 0.0, 0.5, m, -1, true);
  Walls walls;
  ASSERT_TRUE(walls.create(0, -10.0, -0.45, 10.0, -0.45, 1.0, 1.0, 0.0));
  VerletList l;
  l.build(p, walls, {}, 0.1, 2, 1);
  ASSERT_EQ(l.pairCount(), 3u);
  for (uint32_t k = 0; k < 3; ++k)
    l.pairFs[k] = 10.0 + k; // (0,1) 10, (1,2) 11, (2,3) 12
  ASSERT_EQ(l.wallOffset[4], 4u);
  l.wallFs[2] = 42.0; // particle 2 on the floor
  l.build(p, walls, {}, 0.1, 2, 1);
  EXPECT_EQ(historyOf(l, 1, 2), 11.0);
  // Reverse the particles: old i -> 3 - i.
  std::vector<uint32_t> order = {3, 2, 1, 0};
  std::vector<int64_t> oldToNew = {3, 2, 1, 0};
  p.reorder(order);
  l.remap(oldToNew, 4);
  l.build(p, walls, {}, 0.1, 2, 2);
  EXPECT_EQ(historyOf(l, 2, 3), 10.0);
  EXPECT_EQ(historyOf(l, 1, 2), 11.0);
  EXPECT_EQ(historyOf(l, 0, 1), 12.0);
  EXPECT_EQ(l.wallFs[l.wallOffset[1]], 42.0);
}

// A shuffle with deletions: every surviving pair and wall entry keeps its history, keyed by
// the particles' stable ids, and the re-keyed rows are in CSR order (partners ascending).
TEST(VerletList, RemapKeepsHistoryThroughShuffleAndDeletion) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pos(0.0, 12.0), rad(0.3, 0.6);
  ParticleStore p;
  Material m;
  m.density = 1.0;
  for (int k = 0; k < 300; ++k)
    p.add(pos(rng), pos(rng), rad(rng), m, -1, true);
  Walls walls;
  ASSERT_TRUE(walls.create(0, -1.0, 0.5, 13.0, 0.5, 1.0, 1.0, 0.0));
  ASSERT_TRUE(walls.create(1, 0.5, 13.0, 0.5, -1.0, 1.0, 1.0, 0.0));
  VerletList l;
  l.build(p, walls, {}, 0.1, 16, 2);
  ASSERT_GT(l.pairCount(), 300u);
  ASSERT_GT(l.wallIndex.size(), 20u);
  auto pairKey = [&](uint32_t i, uint32_t j) {
    const uint64_t a = std::min(p.id[i], p.id[j]), b = std::max(p.id[i], p.id[j]);
    return 1000.0 * static_cast<double>(a) + static_cast<double>(b) + 1.0;
  };
  auto wallKey = [&](uint32_t i, uint32_t w) { return 10.0 * static_cast<double>(p.id[i]) + w + 1.0; };
  // History on every other entry; the others stay 0 and are dropped by the remap.
  for (uint32_t i = 0; i < p.size(); ++i) {
    for (uint32_t k = l.pairOffset[i]; k < l.pairOffset[i + 1]; ++k)
      l.pairFs[k] = k % 2 ? pairKey(i, l.pairJ[k]) : 0.0;
    for (uint32_t e = l.wallOffset[i]; e < l.wallOffset[i + 1]; ++e)
      l.wallFs[e] = e % 2 ? wallKey(i, l.wallIndex[e]) : 0.0;
  }
  std::vector<uint32_t> order;
  for (uint32_t i = 0; i < p.size(); ++i)
    if (i % 5 != 3)
      order.push_back(i);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<int64_t> oldToNew(p.size(), -1);
  for (std::size_t k = 0; k < order.size(); ++k)
    oldToNew[order[k]] = static_cast<int64_t>(k);
  // The histories that survive: both ends kept.
  std::vector<double> expectPairs, expectWalls;
  for (uint32_t i = 0; i < p.size(); ++i) {
    for (uint32_t k = l.pairOffset[i]; k < l.pairOffset[i + 1]; ++k)
      if (l.pairFs[k] != 0.0 && oldToNew[i] >= 0 && oldToNew[l.pairJ[k]] >= 0)
        expectPairs.push_back(l.pairFs[k]);
    for (uint32_t e = l.wallOffset[i]; e < l.wallOffset[i + 1]; ++e)
      if (l.wallFs[e] != 0.0 && oldToNew[i] >= 0)
        expectWalls.push_back(l.wallFs[e]);
  }
  p.reorder(order);
  l.remap(oldToNew, order.size());
  ASSERT_EQ(l.pairOffset.size(), order.size() + 1);
  ASSERT_EQ(l.wallOffset.size(), order.size() + 1);
  std::vector<double> gotPairs, gotWalls;
  for (uint32_t i = 0; i < order.size(); ++i) {
    for (uint32_t k = l.pairOffset[i]; k < l.pairOffset[i + 1]; ++k) {
      EXPECT_GT(l.pairJ[k], i);
      if (k > l.pairOffset[i])
        EXPECT_GT(l.pairJ[k], l.pairJ[k - 1]);
      EXPECT_EQ(l.pairFs[k], pairKey(i, l.pairJ[k]));
      gotPairs.push_back(l.pairFs[k]);
    }
    for (uint32_t e = l.wallOffset[i]; e < l.wallOffset[i + 1]; ++e) {
      if (e > l.wallOffset[i])
        EXPECT_GT(l.wallIndex[e], l.wallIndex[e - 1]);
      EXPECT_EQ(l.wallFs[e], wallKey(i, l.wallIndex[e]));
      gotWalls.push_back(l.wallFs[e]);
    }
  }
  for (auto *v : {&expectPairs, &expectWalls, &gotPairs, &gotWalls})
    std::sort(v->begin(), v->end());
  EXPECT_EQ(gotPairs, expectPairs);
  EXPECT_EQ(gotWalls, expectWalls);
  ASSERT_GT(gotPairs.size(), 100u);
  // The next build carries every surviving history over to its pair.
  l.build(p, walls, {}, 0.1, 16, 2);
  for (uint32_t i = 0; i < order.size(); ++i)
    for (uint32_t k = l.pairOffset[i]; k < l.pairOffset[i + 1]; ++k)
      if (l.pairFs[k] != 0.0)
        EXPECT_EQ(l.pairFs[k], pairKey(i, l.pairJ[k]));
}

// The lists the build must give, from their definition by brute force: row i holds every
// j > i with |x_j - x_i| < R_i + R_j + skin or an intact bond (i, j), ascending, with that
// bond's index; its wall row every wall w with distance < R_i + skin and side > -skin.
struct ExpectedLists {
  std::vector<std::vector<std::pair<uint32_t, int32_t>>> pairs;
  std::vector<std::vector<uint32_t>> walls;
};

ExpectedLists bruteForce(const ParticleStore &p, const Walls &walls,
                         const BondTable &bonds, double skin) {
  const std::size_t n = p.size();
  ExpectedLists e;
  e.pairs.resize(n);
  e.walls.resize(n);
  for (uint32_t i = 0; i < n; ++i) {
    for (uint32_t j = i + 1; j < n; ++j) {
      int32_t bond = -1;
      for (std::size_t b = 0; b < bonds.size(); ++b)
        if (!bonds.hot[b].broken && bonds.cold[b].a == i && bonds.cold[b].b == j)
          bond = static_cast<int32_t>(b);
      double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], cut = p.radius[i] + p.radius[j] + skin;
      if (bond >= 0 || dx * dx + dy * dy < cut * cut)
        e.pairs[i].emplace_back(j, bond);
    }
    for (uint32_t w = 0; w < walls.size(); ++w) {
      const WallSegment &g = walls.segments()[w];
      double rx = p.x[i] - g.x1, ry = p.y[i] - g.y1;
      double tau = std::clamp(rx * g.ex + ry * g.ey, 0.0, g.len);
      double side = -rx * g.ey + ry * g.ex, dx = rx - tau * g.ex, dy = ry - tau * g.ey;
      if (!(std::sqrt(dx * dx + dy * dy) >= p.radius[i] + skin || side <= -skin))
        e.walls[i].push_back(w);
    }
  }
  return e;
}

// The gather order against its definition: block b's bucket c lists, ascending, the
// block's particles with c incoming entries (the last bucket: more), and the buckets' starts;
// the block's incoming entries follow that order, each particle's in pair order.
void expectGatherOrder(const VerletList &l, const std::vector<uint32_t> &incoming) {
  const std::size_t n = incoming.size(), block = VBOX_GATHER_BLOCK, buckets = VBOX_GATHER_BUCKETS;
  ASSERT_EQ(l.inByCount.size(), n);
  ASSERT_EQ(l.inPairByCount.size(), l.inPair.size());
  ASSERT_EQ(l.inCountStart.size(), (n + block - 1) / block * (buckets + 1));
  for (std::size_t b = 0; b * block < n; ++b) {
    const uint32_t *start = &l.inCountStart[b * (buckets + 1)];
    std::vector<uint32_t> expected;
    EXPECT_EQ(start[0], b * block);
    for (std::size_t c = 0; c < buckets; ++c) {
      for (std::size_t j = b * block; j < std::min(n, (b + 1) * block); ++j)
        if (std::min<std::size_t>(incoming[j], buckets - 1) == c)
          expected.push_back(static_cast<uint32_t>(j));
      EXPECT_EQ(start[c + 1], b * block + expected.size()) << "block " << b << " bucket " << c;
    }
    EXPECT_TRUE(std::equal(expected.begin(), expected.end(), l.inByCount.begin() + b * block))
        << "block " << b;
    std::vector<uint32_t> entries;
    for (uint32_t j : expected)
      for (uint32_t q = l.inOffset[j]; q < l.inOffset[j + 1]; ++q)
        entries.push_back(l.inPair[q]);
    EXPECT_TRUE(std::equal(entries.begin(), entries.end(),
                           l.inPairByCount.begin() + l.inOffset[b * block]))
        << "block " << b;
  }
}

// Every array of the lists against the brute-force definition, the owners and the transpose
// against the rows, and the history against `history(i, j)` (0 for a new pair).
template <typename History>
void expectLists(const VerletList &l, const ExpectedLists &e, History history) {
  const std::size_t n = e.pairs.size();
  ASSERT_EQ(l.pairOffset.size(), n + 1);
  ASSERT_EQ(l.wallOffset.size(), n + 1);
  std::vector<uint32_t> incoming(n, 0);
  for (uint32_t i = 0; i < n; ++i) {
    ASSERT_EQ(l.pairOffset[i + 1] - l.pairOffset[i], e.pairs[i].size()) << "row " << i;
    for (uint32_t q = 0; q < e.pairs[i].size(); ++q) {
      uint32_t k = l.pairOffset[i] + q;
      EXPECT_EQ(l.pairJ[k], e.pairs[i][q].first);
      EXPECT_EQ(l.pairBond[k], e.pairs[i][q].second);
      EXPECT_EQ(l.pairI[k], i);
      EXPECT_EQ(l.pairFs[k], history(i, l.pairJ[k]));
      EXPECT_EQ(l.pairB[k].fx, 0.0);
      ++incoming[l.pairJ[k]];
    }
    ASSERT_EQ(l.wallOffset[i + 1] - l.wallOffset[i], e.walls[i].size()) << "wall row " << i;
    for (uint32_t q = 0; q < e.walls[i].size(); ++q) {
      EXPECT_EQ(l.wallIndex[l.wallOffset[i] + q], e.walls[i][q]);
      EXPECT_EQ(l.wallI[l.wallOffset[i] + q], i);
    }
  }
  for (uint32_t j = 0; j < n; ++j) {
    ASSERT_EQ(l.inOffset[j + 1] - l.inOffset[j], incoming[j]);
    for (uint32_t q = l.inOffset[j]; q < l.inOffset[j + 1]; ++q) {
      EXPECT_EQ(l.pairJ[l.inPair[q]], j);
      if (q > l.inOffset[j])
        EXPECT_LT(l.inPair[q - 1], l.inPair[q]);
    }
  }
  expectGatherOrder(l, incoming);
}

TEST(VerletList, MatchesBruteForceThroughRebuilds) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(0.0, 20.0), rad(0.3, 0.6), step(-0.2, 0.2);
  ParticleStore p;
  Material m;
  m.density = 1.0;
  // Sorted by x, so that chunks are strips and most of them are out of a wall's reach.
  std::vector<std::array<double, 3>> balls(400);
  for (auto &b : balls)
    b = {pos(rng), pos(rng), rad(rng)};
  std::sort(balls.begin(), balls.end());
  for (const auto &b : balls)
    p.add(b[0], b[1], b[2], m, -1, true);
  Walls walls;
  ASSERT_TRUE(walls.create(0, -1.0, 0.5, 21.0, 0.5, 1.0, 1.0, 0.0));   // floor
  ASSERT_TRUE(walls.create(1, 0.5, 21.0, 0.5, -1.0, 1.0, 1.0, 0.0));   // left side
  ASSERT_TRUE(walls.create(2, 10.0, 10.0, 14.0, 13.0, 1.0, 1.0, 0.0)); // inclined, inside
  // Bonds sorted by (a, b): near and far partners, those of every third a broken.
  BondTable bonds;
  for (uint32_t a = 0; a < 400; a += 7)
    for (uint32_t b : {a + 1, a + 50})
      if (b < 400) {
        bonds.append(a, b, VBOX_BOND_ELASTIC);
        bonds.hot.back().broken = (a % 21 == 0) ? 1 : 0;
      }
  const double skin = 0.15;
  auto key = [](uint32_t i, uint32_t j) { return 1000.0 * i + j + 0.5; };
  VerletList l, single;
  l.build(p, walls, bonds, skin, 32, 2);
  expectLists(l, bruteForce(p, walls, bonds, skin), [](uint32_t, uint32_t) { return 0.0; });
  ASSERT_GT(l.pairCount(), 500u);     // 694: rows of about two partners
  ASSERT_GT(l.wallIndex.size(), 30u); // 44 wall candidates
  for (int round = 0; round < 3; ++round) {
    // Every pair gets its key as history, then the particles move and the lists rebuild.
    std::vector<std::vector<uint32_t>> before(p.size());
    for (uint32_t i = 0; i < p.size(); ++i)
      for (uint32_t k = l.pairOffset[i]; k < l.pairOffset[i + 1]; ++k) {
        l.pairFs[k] = key(i, l.pairJ[k]);
        before[i].push_back(l.pairJ[k]);
      }
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.x[i] += step(rng);
      p.y[i] += step(rng);
    }
    l.build(p, walls, bonds, skin, 32, 2);
    expectLists(l, bruteForce(p, walls, bonds, skin), [&](uint32_t i, uint32_t j) {
      return std::binary_search(before[i].begin(), before[i].end(), j) ? key(i, j) : 0.0;
    });
  }
  // One thread and another chunk size give the same lists.
  single.build(p, walls, bonds, skin, 1000, 1);
  EXPECT_EQ(single.pairJ, l.pairJ);
  EXPECT_EQ(single.pairBond, l.pairBond);
  EXPECT_EQ(single.inPair, l.inPair);
  EXPECT_EQ(single.inByCount, l.inByCount);
  EXPECT_EQ(single.inCountStart, l.inCountStart);
  EXPECT_EQ(single.inPairByCount, l.inPairByCount);
  EXPECT_EQ(single.wallIndex, l.wallIndex);
}

// Particles with up to 11 incoming entries (the gather's last bucket takes 7 and more) in
// 2 blocks and a partial third.
TEST(VerletList, GatherOrderBuckets) {
  ParticleStore p;
  Material m;
  m.density = 1.0;
  for (int k = 0; k < 600; ++k)
    p.add(0.05 * (k % 12) + 10.0 * (k / 12), 0.0, 0.5, m, -1, true); // clusters of 12
  VerletList l;
  l.build(p, {}, {}, 0.1, 64, 2);
  std::vector<uint32_t> incoming(p.size(), 0);
  for (uint32_t j : l.pairJ)
    ++incoming[j];
  ASSERT_EQ(*std::max_element(incoming.begin(), incoming.end()), 11u);
  expectGatherOrder(l, incoming);
  EXPECT_EQ(l.inCountStart[2 * (VBOX_GATHER_BUCKETS + 1) + VBOX_GATHER_BUCKETS], 600u);
}

} // namespace
} // namespace vbox
