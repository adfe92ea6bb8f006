// BondTable: creation order, sorting, look-up and re-indexing of the two bond arrays and their
// shared parameters (BondTable.h).
#include "engine/BondTable.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <numeric>
#include <unordered_map>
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
BondParams paramsOfKind(uint32_t kind) {
  BondParams p{};
  p.kind = kind;
  return p;
}

// A parameter record's bits, the key under which equal records are shared.
using ParamsBits = std::array<uint64_t, sizeof(BondParams) / sizeof(uint64_t)>;
static_assert(sizeof(ParamsBits) == sizeof(BondParams), "BondParams is whole words");
ParamsBits bitsOf(const BondParams &p) {
  ParamsBits bits;
  std::memcpy(bits.data(), &p, sizeof p);
  return bits;
}
struct HashBits {
  std::size_t operator()(const ParamsBits &bits) const {
    uint64_t h = 0xcbf29ce484222325ull; // FNV-1a over the words, then a final mix
    for (uint64_t w : bits)
      h = (h ^ w) * 0x100000001b3ull;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};
} // namespace

void BondTable::append(uint32_t a, uint32_t b, uint32_t kind) {
  paramsByBond = false;
  hot.push_back(BondState{});
  hot.back().params = static_cast<uint32_t>(params.size());
  params.push_back(paramsOfKind(kind));
  cold.push_back(coldEnds(a, b));
}

void BondTable::append(const BondTable &more) {
  paramsByBond = false;
  const uint32_t offset = static_cast<uint32_t>(params.size());
  for (BondState h : more.hot) {
    h.params += offset;
    hot.push_back(h);
  }
  cold.insert(cold.end(), more.cold.begin(), more.cold.end());
  params.insert(params.end(), more.params.begin(), more.params.end());
}

BondParams &BondTable::ownParams(std::size_t k) {
  paramsByBond = false;
  const BondParams copy = params[hot[k].params];
  hot[k].params = static_cast<uint32_t>(params.size());
  params.push_back(copy);
  return params.back();
}

BondParams &BondTable::reset(std::size_t k, uint32_t kind) {
  paramsByBond = false;
  hot[k] = BondState{};
  hot[k].params = static_cast<uint32_t>(params.size());
  params.push_back(paramsOfKind(kind));
  cold[k] = coldEnds(cold[k].a, cold[k].b);
  return params.back();
}

BondParams &BondTable::remakeAs(std::size_t k, uint32_t bondKind) {
  return kind(k) != bondKind || hot[k].broken ? reset(k, bondKind) : ownParams(k);
}

void BondTable::shareParams() {
  std::unordered_map<ParamsBits, uint32_t, HashBits> shared;
  std::vector<uint32_t> renumbered(params.size(), UINT32_MAX);
  std::vector<BondParams> firstUse;
  for (BondState &h : hot) {
    uint32_t &to = renumbered[h.params];
    if (to == UINT32_MAX) {
      auto [it, fresh] =
          shared.try_emplace(bitsOf(params[h.params]), static_cast<uint32_t>(firstUse.size()));
      if (fresh)
        firstUse.push_back(params[h.params]);
      to = it->second;
    }
    h.params = to;
  }
  paramsByBond = firstUse.size() * 4 > hot.size();
  if (paramsByBond) {
    std::vector<BondParams> own(hot.size());
    for (std::size_t k = 0; k < hot.size(); ++k) {
      own[k] = firstUse[hot[k].params];
      hot[k].params = static_cast<uint32_t>(k);
    }
    firstUse.swap(own);
  }
  params.swap(firstUse);
}

void BondTable::sortByEnds() {
  if (!std::is_sorted(cold.begin(), cold.end(), endsBefore))
    permuteToSortedEnds();
  shareParams();
}

void BondTable::permuteToSortedEnds() {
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
  paramsByBond = false;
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
    if (cold[k].a >= cold[k].b || cold[k].b >= n || (k > 0 && !endsBefore(cold[k - 1], cold[k])) ||
        hot[k].params >= params.size() || (paramsByBond && hot[k].params != k))
      return false;
  return true;
}

} // namespace vbox
