// StabilityEstimatePass: the critical time step of each run phase, from the phase's material
// kinds, walls, gravity, pile height and fastest wall, through the stability engineer's
// estimateScene (runtime/stability/CriticalTimeStep.h, the same estimate the checker uses),
// and the verdict on the phase's DT. It records; the checker is what refuses a script.
#include "ir/Passes.h"

#include "stability/CriticalTimeStep.h"

#include <cmath>

namespace vbox::ir {
namespace {

stability::MaterialKind toStability(const MaterialKind &kind) {
  stability::MaterialKind out;
  out.model = kind.model == ContactModel::Hertz ? stability::ContactModel::Hertz
                                                : stability::ContactModel::Linear;
  out.density = kind.density;
  out.kn = kind.kn;
  out.ks = kind.ks;
  out.shear = kind.shear;
  out.poiss = kind.poiss;
  out.radius = kind.minRadius;
  out.fric = kind.fric;
  if (kind.parallelBond) {
    out.bondEbmod = kind.ebmod;
    out.bondGbmod = kind.gbmod;
  }
  out.contactBond = kind.contactBond;
  return out;
}

StabilitySummary estimate(const Phase &phase) {
  StabilitySummary summary;
  if (phase.kinds.empty()) {
    summary.reason = "no particles";
    return summary;
  }
  stability::SceneInput input;
  for (const MaterialKind &kind : phase.kinds) {
    if (!kind.known) {
      summary.reason = "materials or radii known only at run time (restored or loaded)";
      return summary;
    }
    if (!(kind.density > 0)) {
      summary.reason = "a material has no density";
      return summary;
    }
    input.kinds.push_back(toStability(kind));
  }
  for (const WallMaterial &wall : phase.walls)
    input.walls.push_back({wall.kn, wall.ks, wall.fric});
  input.mass = phase.features.sphereMass ? stability::MassConvention::Sphere
                                         : stability::MassConvention::Disk;
  input.load.gravity = phase.gravity;
  input.load.pileHeight = phase.pileHeight;
  input.load.impactSpeed = phase.maxSpeed;

  const stability::SceneEstimate e = stability::estimateScene(input);
  summary.estimated = true;
  summary.critical = e.critical;
  summary.safeStep = e.safeStep;
  summary.reason = e.reason;
  if (phase.dt.kind == TimeStep::Fixed && std::isfinite(e.critical)) {
    switch (stability::classifyTimeStep(phase.dt.value, e)) {
    case stability::Verdict::Stable: summary.verdict = StabilitySummary::Stable; break;
    case stability::Verdict::Warned: summary.verdict = StabilitySummary::Warned; break;
    case stability::Verdict::Refused: summary.verdict = StabilitySummary::Refused; break;
    }
  } else if (phase.dt.kind == TimeStep::Fixed) {
    summary.verdict = StabilitySummary::Stable; // nothing stiff limits the step
  }
  return summary;
}

class StabilityEstimatePass final : public ScenePass {
public:
  const char *name() const override { return "stability-estimate"; }
  void run(Scene &scene, std::vector<Issue> &) override {
    for (Phase &phase : scene.phases)
      phase.stability = estimate(phase);
  }
};

} // namespace

std::unique_ptr<ScenePass> createStabilityEstimatePass() {
  return std::make_unique<StabilityEstimatePass>();
}

} // namespace vbox::ir
