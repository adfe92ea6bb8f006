// FinalStateDifference: pairing and the error measures (FinalStateDifference.h).
#include "FinalStateDifference.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <tuple>
#include <utility>

namespace vbox::study {

namespace {

/// The finest run's particles in square cells of `cell` metres, for the pair search.
class CellIndex {
public:
  CellIndex(const std::vector<FinalParticle> &rows, double cell) : cell_(cell) {
    for (std::size_t i = 0; i < rows.size(); ++i)
      cells_[key(rows[i].x, rows[i].y)].push_back(i);
  }
  template <class Visit> void near(double x, double y, Visit visit) const {
    const auto [cx, cy] = key(x, y);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        auto found = cells_.find({cx + dx, cy + dy});
        if (found != cells_.end())
          for (std::size_t i : found->second)
            visit(i);
      }
  }

private:
  std::pair<std::int64_t, std::int64_t> key(double x, double y) const {
    return {static_cast<std::int64_t>(std::floor(x / cell_)), static_cast<std::int64_t>(std::floor(y / cell_))};
  }
  double cell_;
  std::map<std::pair<std::int64_t, std::int64_t>, std::vector<std::size_t>> cells_;
};

bool sameRadius(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(a, b); }

/// Highest particle top per bin of `width` metres from x = `origin`.
std::map<std::int64_t, double> topProfile(const std::vector<FinalParticle> &rows, double origin, double width) {
  std::map<std::int64_t, double> top;
  for (const FinalParticle &p : rows) {
    const auto bin = static_cast<std::int64_t>(std::floor((p.x - origin) / width));
    auto [slot, added] = top.emplace(bin, p.y + p.r);
    if (!added)
      slot->second = std::max(slot->second, p.y + p.r);
  }
  return top;
}

} // namespace

std::vector<FinalParticle> finalParticles(const XyrParticles &file) {
  std::vector<FinalParticle> particles(file.x.size());
  for (std::size_t i = 0; i < particles.size(); ++i)
    particles[i] = {file.x[i], file.y[i], file.r[i]};
  return particles;
}

StateDifference compareFinalStates(const std::vector<FinalParticle> &finest,
                                   const std::vector<FinalParticle> &run) {
  StateDifference d;
  if (finest.empty() || run.empty()) {
    d.unmatched = finest.size() + run.size();
    return d;
  }
  double sumR = 0, maxR = 0, minX = finest.front().x;
  for (const FinalParticle &p : finest) {
    sumR += p.r;
    maxR = std::max(maxR, p.r);
    minX = std::min(minX, p.x);
  }
  const double meanR = sumR / static_cast<double>(finest.size());
  const double reach = 2.0 * maxR;
  CellIndex index(finest, reach);
  std::vector<std::tuple<double, std::size_t, std::size_t>> candidates; // (distance², run, finest)
  for (std::size_t i = 0; i < run.size(); ++i)
    index.near(run[i].x, run[i].y, [&](std::size_t j) {
      const double dx = run[i].x - finest[j].x, dy = run[i].y - finest[j].y;
      const double d2 = dx * dx + dy * dy;
      if (d2 <= reach * reach && sameRadius(run[i].r, finest[j].r))
        candidates.emplace_back(d2, i, j);
    });
  std::sort(candidates.begin(), candidates.end());
  std::vector<bool> runTaken(run.size()), finestTaken(finest.size());
  double sumD2 = 0;
  for (const auto &[d2, i, j] : candidates) {
    if (runTaken[i] || finestTaken[j])
      continue;
    runTaken[i] = finestTaken[j] = true;
    sumD2 += d2;
    ++d.matched;
  }
  d.unmatched = finest.size() + run.size() - 2 * d.matched;
  d.rmsOverMeanRadius = d.matched ? std::sqrt(sumD2 / static_cast<double>(d.matched)) / meanR : 0;
  d.binWidth = 4.0 * meanR;
  const auto finestTop = topProfile(finest, minX, d.binWidth);
  const auto runTop = topProfile(run, minX, d.binWidth);
  for (const auto &[bin, top] : finestTop) {
    auto other = runTop.find(bin);
    if (other != runTop.end())
      d.topProfileMax = std::max(d.topProfileMax, std::fabs(other->second - top));
  }
  return d;
}

} // namespace vbox::study
