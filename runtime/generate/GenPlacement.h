// GenPlacement: GEN, random sequential placement of non-overlapping disks in a rectangle with
// radii drawn from a discrete list, around the particles that already exist, until NUM are
// placed or the rectangle is full (LANGUAGE.md §3 GEN; docs/generation.md "GEN").
//
// Rules (why: docs/generation.md):
//   - Every generated disk lies wholly inside the rectangle: its centre is in
//     [xMin + r, xMax - r] × [yMin + r, yMax - r]. The manual's GEN rectangles coincide with
//     its walls, so no particle starts overlapping a wall.
//   - No generated disk overlaps an existing or generated one (centre distance >= r1 + r2;
//     touching is allowed).
//   - Each particle's radius is drawn with equal chance from the listed values (a value listed
//     twice is twice as likely). When no disk of some radius fits anywhere any more, that
//     radius is dropped and the draw is made among the rest.
//   - "Full" is decided, not guessed: for each radius the still-available centre region is
//     tracked by a quadtree of cells (Ebeida et al. 2011, maximal Poisson-disk sampling). A
//     cell is dropped once one disk's exclusion zone covers it; cells that keep rejecting
//     darts are split into four. A radius is exhausted when no cell is left, or (a bound on
//     work, reached only for slivers) when cells of 2^-40 of the first size still reject.
//   - Positions are uniform over the available region: darts go to a uniformly chosen cell,
//     all cells having the same size, and are rejected outside the valid centre rectangle.
// Cost: O(N) for N placed, with a uniform cell grid for the overlap tests.
#pragma once

#include "generate/Random.h"
#include "select/InputError.h"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace vbox {

/// A GEN command in SI units.
struct GenRequest {
  std::uint64_t num = 0;       // NUM: at most this many particles
  std::vector<double> radii;   // RAD DISCRETE values, metres, each > 0
  double xMin = 0, xMax = 0;   // X (xMin xMax)
  double yMin = 0, yMax = 0;   // Y (yMin yMax)
};

/// Particles already in the model, to be avoided (parallel arrays of centres and radii).
struct ExistingDisks {
  std::span<const double> x, y, r;
};

/// The particles GEN placed, in placement order.
struct GenResult {
  std::vector<double> x, y, r;
  bool full = false;           // stopped because no listed radius fits any more
  std::uint64_t darts = 0;     // candidate positions tried (placed + rejected)
};

/// Most particles one GEN may make; more would not fit in memory (about 250 bytes each in
/// the engine), so it is surely a unit mistake.
inline constexpr std::uint64_t kMaxGenParticles = 100'000'000;

/// Checks the request: a non-empty list of positive finite radii, a finite rectangle with
/// xMin < xMax and yMin < yMax, and min(NUM, what fits at the densest packing) <=
/// kMaxGenParticles. A radius too large for the rectangle is not an error: GEN then places
/// none of it and says so through the count.
std::optional<InputError> validateGen(const GenRequest& request);

/// Runs GEN. `request` must have passed validateGen. Draws from `random` (the model's one
/// generator, so successive GENs continue one stream and a checkpoint resumes it).
GenResult placeParticles(const GenRequest& request, ExistingDisks existing, Random& random);

} // namespace vbox
