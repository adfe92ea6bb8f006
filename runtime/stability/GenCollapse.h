// Collapse of a generated (GEN) pack under gravity: fall, impact speed and the DT that resolves
// the impact (PHYSICS.md §5, §9; docs/stability.md "Collapse of a generated pack").
//
// GEN places disks by random sequential addition at about 0.55-0.60 of the area; gravity then
// packs them to a settled random pack (SceneLoad::packing, 0.85). Particles above the compaction
// front fall freely until it reaches them, so a particle at height y of the region falls
// y·(1 − φ_placed/φ_settled), the top one the whole collapse, and hits the settled pile at
// √(2·g·(1−α)·drop): Cundall local damping DAMP α opposes the weight of a falling particle and
// leaves g(1−α). Its depth is Johnson's impact (wallImpact: full mass, the settled pile holds
// its partner); the instability guard stops a contact whose overlap plus one step's closing
// reaches a full radius (runtime/integrate/InstabilityGuard.h), so DT must keep the step's
// advance v·DT within the margin the impact leaves.
#pragma once

#include "stability/ContactDepthLimits.h"
#include "stability/CriticalTimeStep.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace vbox::stability {

/// The saturation fraction of 2D random sequential addition of equal disks (Zhang and Torquato
/// 2013): the least a full GEN covers (60/80 m radii fill 0.595, docs/generation.md), so the
/// collapse and impact speed derived from it err on the fast side.
inline constexpr double kRsaJammingFraction = 0.5470735;

/// The share of the margin between the impact's depth and a full radius that one step's advance
/// may take. Measured (docs/stability.md): a collapse drives contacts about 1.2x deeper than
/// Johnson's free impact (0.80-0.85 R against 0.70 R in extens_rigid), the falling column
/// pushing from behind; at half the margin the run survives, at the full margin it stops.
inline constexpr double kCollapseMarginShare = 0.5;


/// A GEN command as the checker knows it before the run.
struct GenRegion {
  double count = 0.0;          // NUM
  std::vector<double> radii;   // RAD DISCRETE values, equal chance each, m
  double width = 0.0;          // m, x extent of the region
  double height = 0.0;         // m, y extent of the region
};

/// Area fraction GEN covers: NUM disks of the mean listed area over the region, at most
/// kRsaJammingFraction (GEN stops when the region is full).
double generatedFraction(const GenRegion& region);

/// How far the top of the pack falls to reach the settled pile: height·(1 − placed/settled);
/// 0 when GEN already packs at least as densely as the settled pack.
double collapseDrop(double height, double placedFraction, double settledFraction);

/// Acceleration of a particle falling under gravity g with local damping α: |g|·(1−α).
double fallingAcceleration(double gravity, double damp);

/// Speed after falling `drop` under gravity g with local damping α: √(2·g·(1−α)·drop).
double collapseSpeed(double gravity, double damp, double drop);

struct GenCollapse {
  double placedFraction = 0.0;
  double drop = 0.0;          // m
  double speed = 0.0;         // m/s at the impact
  double overlapRatio = 0.0;  // Johnson's depth / R, deepest kind
  double closingRatio = 0.0;  // speed·dt / smallest radius
  double minRadius = 0.0;     // m
  double resolvedStep = 0.0;  // s, the largest DT whose step stays within the margin share
                              // or within kFastClosingRatio
  bool fallComplete = false;  // the time given covers the top's whole fall
  Verdict verdict = Verdict::Stable;
};

/// The collapse of `region` made of `kinds` (one per listed radius, each with its material;
/// `pile` gives the mass convention, the Hertz wall option is not used: the partner is a ball)
/// under |g| = pile.load.gravity onto a pile of pile.load.packing, at time step dt.
/// With the step's advance above kFastClosingRatio: refused when Johnson's depth plus one
/// step's advance reaches a full radius (the guard surely stops it), warned when the step takes
/// more than kCollapseMarginShare of the margin; stable otherwise or without gravity. `fallTime` (s since the pack began to fall, at the end
/// of the run judged) caps the speed at g(1−α)·fallTime: a short first CYC ends before the top
/// lands (it has fallen all the way after √(2·drop/(g(1−α)))).
GenCollapse genCollapse(const SceneInput& pile, const GenRegion& region, double dt,
                        double fallTime = INFINITY);

} // namespace vbox::stability
