// StabilityEstimatePass: each run phase's stability estimate is the checker's time-step
// check of that run (frontend/CheckTimeStep.cpp: stability::estimateScene, with particles
// whose places are known the stricter of it and stability::estimatePack, and the wall-speed
// classification), carried by buildScene; one estimate, so --emit-scene shows what --check
// decided. It records; the checker is what refuses a script.
#include "ir/Passes.h"

namespace vbox::ir {
namespace {

class StabilityEstimatePass final : public ScenePass {
public:
  const char *name() const override { return "stability-estimate"; }
  void run(Scene &scene, std::vector<Issue> &issues) override {
    if (scene.checkedTimeSteps.empty()) {
      for (Phase &phase : scene.phases)
        phase.stability.reason = "the scene was not built from a checked program";
      return;
    }
    if (scene.checkedTimeSteps.size() != scene.phases.size()) {
      issues.push_back({Issue::Error, {}, "stability-estimate: " + std::to_string(scene.phases.size()) +
                                              " run phases but " +
                                              std::to_string(scene.checkedTimeSteps.size()) +
                                              " checked by the checker"});
      return;
    }
    for (std::size_t i = 0; i < scene.phases.size(); ++i) {
      Phase &phase = scene.phases[i];
      const StabilitySummary &checked = scene.checkedTimeSteps[i];
      // The checker checked the DT the script sets; a different one here is a builder bug.
      if (phase.dt.kind == TimeStep::Fixed && checked.dt && *checked.dt != phase.dt.value) {
        issues.push_back({Issue::Error, scene.ops[phase.op].loc,
                          "stability-estimate: the checker checked another time step"});
        return;
      }
      phase.stability = checked;
    }
  }
};

} // namespace

std::unique_ptr<ScenePass> createStabilityEstimatePass() {
  return std::make_unique<StabilityEstimatePass>();
}

} // namespace vbox::ir
