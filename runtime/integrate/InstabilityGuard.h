// Instability guard (issue 3, PHYSICS.md §9): which deep overlaps are numerical trouble, the
// count of the physical ones, and the stop message naming step, particle, cause and DT.
#ifndef VBOX_INTEGRATE_INSTABILITYGUARD_H
#define VBOX_INTEGRATE_INSTABILITYGUARD_H

#include "stability/ContactDepthLimits.h"

#include <cstdint>
#include <set>
#include <string>
#include <utility>

namespace vbox {

class ParticleStore;

/// Guard codes beside the kernels' VBOX_GUARD_* (whose VBOX_GUARD_OVERLAP only asks the engine
/// to look: a deep contact closing fast, stopped or counted by judgeDeepContact).
inline constexpr int64_t kGuardKineticGrowth = 3;  ///< energy created from nothing
inline constexpr int64_t kGuardOverlapStep = 4;    ///< deep, closing fast, DT above its local limit
inline constexpr int64_t kGuardOverlapCrossing = 5; ///< the smaller centre reaches the other body


/// One contact as the guard sees it after a step: overlap and closing per step over the smaller
/// radius, DT, and `localLimit`, the guaranteed stable step of the particles it joins from their
/// current contacts (kGuaranteedFactor x PFC sqrt(m/k_tran), sqrt(I/k_rot) x the DAMP factor,
/// stability/CriticalTimeStep.h), the smaller of the two.
struct DeepContact {
  double overlapRatio = 0.0;
  double closingRatio = 0.0;
  double dt = 0.0;
  double localLimit = 0.0;
};

enum class DeepVerdict { NotDeep, Physical, StepTooLarge, CentresCrossing };

/// Deep alone is no instability: a Hertz impact at the 200 m/s a collapsing loose pack reaches
/// overlaps 0.4-0.5 R exactly resolved. A deep contact is numerical trouble only when its
/// centres (nearly) coincide within the step, or when it closes fast with DT above the guaranteed step of its
/// own particles at their current stiffness (a diverging contact stiffens until it does).
/// Any other contact past R/2 is Physical (a deep quasi-static one too).
DeepVerdict judgeDeepContact(const DeepContact &c);

/// Physically deep contacts of a run: counted and reported, not silent.
struct DeepOverlapReport {
  uint64_t contacts = 0;      ///< distinct contacts (particle pairs, particle-wall) judged Physical
                              ///< (seen while tracking: InstabilityGuard docs in docs/physics.md)
  double deepestRatio = 0.0;  ///< deepest overlap / smaller radius seen while tracking them
  uint64_t deepestStep = 0;
  uint64_t deepestId = 0;     ///< stable id of the smaller particle of that contact
  double largestStepRatio = 0.0; ///< max DT / localLimit over the Physical contacts
};

/// The record of physically deep contacts, keyed by stable ids so that list rebuilds and
/// re-sorting do not count a contact twice.
class DeepOverlapLog {
public:
  /// A Physical contact between stable ids a and b (a wall: b = kWallKey - wall index), DT
  /// over its local limit; true the first time any contact is recorded (the one-time warning).
  bool recordPhysical(uint64_t a, uint64_t b, double stepRatio);
  /// Any deep contact seen while tracking, for the deepest ratio.
  void observeDepth(double ratio, uint64_t step, uint64_t id);
  const DeepOverlapReport &report() const { return report_; }

  static constexpr uint64_t kWallKey = UINT64_MAX;

private:
  std::set<std::pair<uint64_t, uint64_t>> seen_;
  DeepOverlapReport report_;
};

/// The one-time warning at the first physically deep contact, with advice.
std::string deepOverlapWarning(uint64_t step, uint64_t id, const DeepContact &c);

/// The one-time warning at the first wall crossing: particle `id` went from touching wall
/// `wall` on its active side to behind its line in one step (at DT `dt`).
std::string wallCrossingWarning(uint64_t step, uint64_t id, int64_t wall, double dt);

/// The end-of-run line (empty without deep contacts), e.g. "312 contacts past R/2, deepest
/// 0.62 R at step 640 (particle id 15214), DT at most 0.70 of their local limit".
std::string deepOverlapSummary(const DeepOverlapReport &r);

/// What the time-step verdict of a stop message compares DT with: over the particles of the
/// last good state, the expected divergence limit min kPackFactor x PFC x DAMP factor, and
/// the guaranteed bound min kGuaranteedFactor x PFC x DAMP factor.
struct StepLimits {
  double critical = 0.0;
  double guaranteed = 0.0;
};

/// The message of an instability stop: step, particle id and position, what went wrong
/// (a VBOX_GUARD_* or kGuard* code; `contact` details the overlap codes), and DT against the
/// limits of the last good state.
std::string instabilityMessage(const ParticleStore &p, uint64_t step, int64_t code,
                               std::size_t particle, double dt, const DeepContact &contact,
                               const StepLimits &limits);

} // namespace vbox

#endif
