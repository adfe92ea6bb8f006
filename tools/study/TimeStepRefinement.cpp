// TimeStepRefinement: DT/f with step counts times f, on the Scene IR (TimeStepRefinement.h).
#include "TimeStepRefinement.h"

#include <algorithm>

namespace vbox::study {

StudyProbes chooseProbes(const ir::Scene &scene, const std::string &finalExport) {
  StudyProbes probes;
  probes.finalExport = finalExport;
  std::int64_t cycSteps = 0;
  for (const ir::Op &op : scene.ops) {
    if (const auto *history = op.as<ir::HistoryOp>())
      probes.residualHistory = std::max(probes.residualHistory, history->id + 1);
    if (const auto *run = op.as<ir::RunOp>())
      cycSteps += run->steps;
  }
  probes.residualInterval = cycSteps > 0 ? std::max<std::int64_t>(1, cycSteps / 50) : 100;
  return probes;
}

std::optional<ir::Scene> refineTimeStep(const ir::Scene &scene, std::int64_t factor,
                                        const StudyProbes &probes, std::string &why) {
  using Key = ir::SetParamOp::Key;
  ir::Scene refined;
  refined.name = scene.name;
  refined.groups = scene.groups;
  bool hasDt = false;
  std::size_t firstRun = 0, lastRun = 0;
  for (const ir::Op &op : scene.ops) {
    ir::Op copy = op;
    if (auto *set = copy.as<ir::SetParamOp>()) {
      if (set->key == Key::Frac) {
        why = "SET FRAC chooses the time step at run time; the study needs SET DT";
        return std::nullopt;
      }
      if (set->key == Key::Dt) {
        set->value /= static_cast<double>(factor);
        hasDt = true;
      }
      const bool stepInterval = set->key == Key::SaveInterval || set->key == Key::PrintInterval ||
                                set->key == Key::PsInterval || set->key == Key::VtkInterval;
      if (stepInterval && set->value > 0)
        set->value *= static_cast<double>(factor);
    } else if (auto *run = copy.as<ir::RunOp>()) {
      run->steps *= factor;
    } else if (auto *history = copy.as<ir::HistoryOp>()) {
      history->interval *= factor;
    }
    refined.ops.push_back(std::move(copy));
    if (ir::isRun(op)) {
      lastRun = refined.ops.size();
      if (firstRun == 0)
        firstRun = lastRun;
    }
  }
  if (!hasDt) {
    why = "the scene has no SET DT to refine";
    return std::nullopt;
  }
  if (lastRun == 0) {
    why = "the scene takes no time steps (no CYC or IMPLE)";
    return std::nullopt;
  }
  ir::ExportOp everything;
  everything.path = probes.finalExport;
  refined.ops.insert(refined.ops.begin() + static_cast<std::ptrdiff_t>(lastRun),
                     ir::Op{refined.ops[lastRun - 1].loc, ir::OpPayload(std::move(everything))});
  ir::HistoryOp residual;
  residual.id = probes.residualHistory;
  residual.interval = probes.residualInterval * factor;
  residual.quantity = ir::HistQuantity::Residual;
  refined.ops.insert(refined.ops.begin() + static_cast<std::ptrdiff_t>(firstRun - 1),
                     ir::Op{refined.ops[firstRun - 1].loc, ir::OpPayload(std::move(residual))});
  return refined;
}

} // namespace vbox::study
