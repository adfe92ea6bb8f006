// GLine: the row of GLINE (LANGUAGE.md §3 GLINE); the end rule is stated in GLine.h.
#include "generate/GLine.h"

#include <cassert>
#include <cmath>

namespace vbox {

namespace {

constexpr double kEndTolerance = 1e-9; // of a spacing: P2 on the last centre up to rounding

/// Number of spacings that fit from P1 to P2, with a centre landing on P2 up to rounding.
double spacingsToEnd(const GLineRequest& req, double& length, double& spacing) {
  length = std::hypot(req.x2 - req.x1, req.y2 - req.y1);
  spacing = 2.0 * req.radius * req.cratio;
  return std::floor(length / spacing + kEndTolerance);
}

} // namespace

std::optional<InputError> validateGLine(const GLineRequest& req) {
  if (!std::isfinite(req.x1) || !std::isfinite(req.y1) || !std::isfinite(req.x2) ||
      !std::isfinite(req.y2))
    return InputError{"GLINE P1 and P2 must be finite points"};
  if (!std::isfinite(req.radius) || !(req.radius > 0))
    return InputError{"GLINE RAD " + numberText(req.radius) + " must be a positive finite number"};
  if (!std::isfinite(req.cratio) || !(req.cratio > 0) || !(req.cratio <= 1.0))
    return InputError{"GLINE CRATIO " + numberText(req.cratio) +
                      " is outside (0, 1]: it is the centre distance over the sum of radii, "
                      "1 for touching particles"};
  double length, spacing;
  const double n = spacingsToEnd(req, length, spacing) + 1.0;
  if (n > static_cast<double>(kMaxGLineParticles))
    return InputError{"GLINE would make " + numberText(n) + " particles (more than " +
                      std::to_string(kMaxGLineParticles) + "); check RAD, CRATIO and the units"};
  return std::nullopt;
}

void placeRow(const GLineRequest& req, std::vector<double>& x, std::vector<double>& y) {
  assert(!validateGLine(req));
  double length, spacing;
  const double last = spacingsToEnd(req, length, spacing);
  const auto n = static_cast<std::size_t>(last) + 1;
  const bool endsOnP2 = length > 0 && std::fabs(last * spacing - length) <= kEndTolerance * spacing;
  // Unit direction: exactly (±1, 0) or (0, ±1) for axis-parallel rows, whose centres are then
  // exact multiples of the spacing from P1.
  const double ux = length > 0 ? (req.x2 - req.x1) / length : 0.0;
  const double uy = length > 0 ? (req.y2 - req.y1) / length : 0.0;
  x.reserve(x.size() + n);
  y.reserve(y.size() + n);
  for (std::size_t k = 0; k < n; ++k) {
    if (k + 1 == n && endsOnP2 && k > 0) {
      x.push_back(req.x2);
      y.push_back(req.y2);
      break;
    }
    // Each centre from its own index (no accumulated rounding along the row).
    const double along = static_cast<double>(k) * spacing;
    x.push_back(req.x1 + along * ux);
    y.push_back(req.y1 + along * uy);
  }
}

} // namespace vbox
