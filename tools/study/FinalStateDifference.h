// FinalStateDifference: how far one run's final particles lie from the finest run's, the
// error measures of `vboxc --study dt` (issue 6): RMS displacement over the mean radius and
// the top-surface profile difference.
#pragma once

#include "generate/LoadXyr.h"

#include <cstddef>
#include <vector>

namespace vbox::study {

/// One particle of a final-state EXP file: centre and radius (m).
struct FinalParticle {
  double x = 0, y = 0, r = 0;
};

/// The particles of an EXP file as LOAD's own reader returns them (generate/LoadXyr.h).
std::vector<FinalParticle> finalParticles(const XyrParticles &file);

struct StateDifference {
  double rmsOverMeanRadius = 0;  ///< sqrt(mean |x - x_finest|^2) / mean radius of the finest
  double topProfileMax = 0;      ///< m: max over x bins of |highest top - finest's highest top|
  double binWidth = 0;           ///< m: width of those bins (4 mean radii)
  std::size_t matched = 0;       ///< particles paired with one of the finest run
  std::size_t unmatched = 0;     ///< particles of either run left without a partner
};

/// Pairs the particles of `run` with those of `finest`. EXP files list particles in the
/// engine's storage order, which it re-sorts along a Morton curve as they move, so the order
/// differs between time steps: a particle is paired with the nearest unpaired particle of
/// the same radius (shortest pairs first, candidates within two largest radii). The pairing
/// is exact while the runs differ by less than about half the particle spacing; beyond that
/// the RMS saturates near the spacing (a particle then matches a neighbour).
StateDifference compareFinalStates(const std::vector<FinalParticle> &finest,
                                   const std::vector<FinalParticle> &run);

} // namespace vbox::study
