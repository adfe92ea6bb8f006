// GLine: GLINE, a straight row of equal particles from P1 towards P2 with centre spacing
// 2·RAD·CRATIO (LANGUAGE.md §3 GLINE; PHYSICS.md §7.2 on cratio and rext; docs/generation.md).
//
// Rule for the end of the row: the first centre is P1 and centres follow at the spacing
// along P1→P2 as long as they do not pass P2 (a centre within 1e-9 of a spacing of P2 is put
// exactly on P2). So GLINE P1 (2 10) P2 (40 10) RAD 0.5 makes 39 particles from x = 2 to
// x = 40, and with CRATIO 0.8 it makes 48, the last at x = 39.6. P1 = P2 makes one particle.
#pragma once

#include "select/InputError.h"

#include <optional>
#include <vector>

namespace vbox {

struct GLineRequest {
  double x1 = 0, y1 = 0; // P1, m
  double x2 = 0, y2 = 0; // P2, m
  double radius = 0;     // RAD, m
  double cratio = 1.0;   // CRATIO = centre distance / (r1 + r2), in (0, 1]
};

/// Most particles one GLINE may make; more is surely a unit mistake (a CRATIO of 1e-9).
inline constexpr std::size_t kMaxGLineParticles = 100'000'000;

/// Checks finite points, RAD > 0 and CRATIO in (0, 1], and the particle count limit.
std::optional<InputError> validateGLine(const GLineRequest& request);

/// Appends the centres of the row to x and y (all of radius request.radius).
void placeRow(const GLineRequest& request, std::vector<double>& x, std::vector<double>& y);

} // namespace vbox
