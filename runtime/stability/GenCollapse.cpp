// Collapse of a generated pack under gravity (GenCollapse.h; docs/stability.md "Collapse of a
// generated pack").
#include "stability/GenCollapse.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vbox::stability {

double generatedFraction(const GenRegion& region) {
  double area = region.width * region.height;
  if (region.radii.empty() || !(area > 0.0))
    return 0.0;
  double meanSquare = 0.0;
  for (double r : region.radii)
    meanSquare += r * r / double(region.radii.size());
  double covered = region.count * std::numbers::pi * meanSquare / area;
  return std::min(covered, kRsaJammingFraction);
}

double collapseDrop(double height, double placedFraction, double settledFraction) {
  if (!(settledFraction > 0.0) || placedFraction >= settledFraction)
    return 0.0;
  return height * (1.0 - placedFraction / settledFraction);
}

double fallingAcceleration(double gravity, double damp) {
  return std::fabs(gravity) * (1.0 - std::clamp(damp, 0.0, 1.0));
}

double collapseSpeed(double gravity, double damp, double drop) {
  return std::sqrt(2.0 * fallingAcceleration(gravity, damp) * std::max(0.0, drop));
}

GenCollapse genCollapse(const SceneInput& pile, const GenRegion& region, double dt,
                        double fallTime) {
  GenCollapse c;
  c.placedFraction = generatedFraction(region);
  c.drop = collapseDrop(region.height, c.placedFraction, pile.load.packing);
  double damp = 1.0; // the least damped kind falls fastest
  c.minRadius = INFINITY;
  for (const MaterialKind& k : pile.kinds) {
    damp = std::min(damp, std::max(0.0, k.damp));
    if (k.radius > 0.0)
      c.minRadius = std::min(c.minRadius, k.radius);
  }
  c.speed = collapseSpeed(pile.load.gravity, damp, c.drop);
  double reached = fallingAcceleration(pile.load.gravity, damp) * fallTime;
  c.fallComplete = !(reached < c.speed);
  c.speed = std::min(c.speed, reached);
  if (!(c.speed > 0.0) || !std::isfinite(c.minRadius))
    return c;
  // Johnson's impact with the full mass: a ball of the pile is the partner, held by the pile.
  for (const MaterialKind& k : pile.kinds) {
    SceneInput one;
    one.kinds = {k};
    one.mass = pile.mass;
    one.hertzWall = HertzWallMode::A; // R̃ = R, the ball-ball value for equal radii
    c.overlapRatio =
        std::max(c.overlapRatio, wallImpact(one, {k.kn, k.ks, k.fric}, c.speed).overlapRatio);
  }
  c.closingRatio = c.speed * dt / c.minRadius;
  double allowed =
      std::max(kFastClosingRatio, kCollapseMarginShare * std::max(0.0, 1.0 - c.overlapRatio));
  c.resolvedStep = allowed * c.minRadius / c.speed;
  if (c.closingRatio <= allowed)
    return c;
  c.verdict = c.overlapRatio + c.closingRatio >= kCrossingOverlapRatio ? Verdict::Refused : Verdict::Warned;
  return c;
}

} // namespace vbox::stability
