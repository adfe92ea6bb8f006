// BondTable: creation order, sorting, look-up and re-indexing of the two bond arrays (BondTable.h).
#include "engine/BondTable.h"

#include <algorithm>
#include <numeric>
#include <utility>

namespace vbox {

namespace {
bool endsBefore(const BondCold &l, const BondCold &r) {
  return l.a != r.a ? l.a < r.a : l.b < r.b;
}
// A cold record with ends (a, b) and every other field zero.
BondCold coldEnds(uint32_t a, uint32_t b) {
  BondCold c{};
  c.a = a;
  c.b = b;
  return c;
}
} // namespace

void resetBond(BondState &hot, BondCold &cold, uint32_t kind) {
  hot = BondState{};
  hot.kind = kind;
  cold = coldEnds(cold.a, cold.b);
}

void BondTable::append(uint32_t a, uint32_t b) {
  hot.push_back(BondState{});
  cold.push_back(coldEnds(a, b));
}

void BondTable::append(const BondTable &more) {
  hot.insert(hot.end(), more.hot.begin(), more.hot.end());
  cold.insert(cold.end(), more.cold.begin(), more.cold.end());
}

void BondTable::sortByEnds() {
  if (std::is_sorted(cold.begin(), cold.end(), endsBefore))
    return;
  std::vector<std::size_t> order(size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t l, std::size_t r) { return endsBefore(cold[l], cold[r]); });
  // Entry k takes the bond at order[k]; follow each cycle of the permutation in place (no
  // second copy of the table), marking a placed entry by order[k] = k.
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (order[i] == i)
      continue;
    const BondState h = hot[i];
    const BondCold c = cold[i];
    std::size_t k = i;
    while (order[k] != i) {
      std::size_t from = order[k];
      hot[k] = hot[from];
      cold[k] = cold[from];
      order[k] = k;
      k = from;
    }
    hot[k] = h;
    cold[k] = c;
    order[k] = k;
  }
}

int64_t BondTable::find(uint32_t a, uint32_t b) const {
  const BondCold key = coldEnds(a, b);
  auto it = std::lower_bound(cold.begin(), cold.end(), key, endsBefore);
  if (it != cold.end() && it->a == a && it->b == b)
    return it - cold.begin();
  return -1;
}

uint64_t BondTable::intactCount() const {
  return static_cast<uint64_t>(
      std::count_if(hot.begin(), hot.end(), [](const BondState &h) { return !h.broken; }));
}

void BondTable::remap(const std::vector<int64_t> &oldToNew) {
  std::size_t kept = 0;
  for (std::size_t k = 0; k < size(); ++k) {
    int64_t a = oldToNew[cold[k].a], b = oldToNew[cold[k].b];
    if (a < 0 || b < 0)
      continue;
    BondState h = hot[k];
    BondCold c = cold[k];
    if (a > b) {
      std::swap(a, b);
      h.m = -h.m; // the moment acts on B and its reaction on A (PHYSICS §3.4)
    }
    c.a = static_cast<uint32_t>(a);
    c.b = static_cast<uint32_t>(b);
    hot[kept] = h;
    cold[kept] = c;
    ++kept;
  }
  hot.resize(kept);
  cold.resize(kept);
  sortByEnds();
}

bool BondTable::consistentFor(std::size_t n) const {
  if (hot.size() != cold.size())
    return false;
  for (std::size_t k = 0; k < cold.size(); ++k)
    if (cold[k].a >= cold[k].b || cold[k].b >= n || (k > 0 && !endsBefore(cold[k - 1], cold[k])))
      return false;
  return true;
}

} // namespace vbox
