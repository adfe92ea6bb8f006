// The top surface of the model (--surfaceshow): the highest particle top in each column bin.
#pragma once

#include "io/Frame.h"

#include <vector>

namespace vbox::draw {

struct SurfacePoint {
  double x, y; ///< m
};

/// The top surface as runs of connected points. The model is cut into vertical bins of width
/// `binWidth` (m) starting at the smallest particle left edge; a bin's height is the highest
/// y + r of the particles whose centre lies in it, its point sits at the bin centre. A bin with
/// no particle ends a run, so gaps (a wall, eroded ground) are not bridged. Particles flung
/// above the pile count like any other. binWidth <= 0 uses twice the largest radius.
std::vector<std::vector<SurfacePoint>> topSurface(const io::ParticleColumns &particles, double binWidth = 0);

} // namespace vbox::draw
