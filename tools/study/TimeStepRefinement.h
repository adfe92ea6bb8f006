// TimeStepRefinement: the Scene IR transform of `vboxc --study dt` (issue 6): the same scene
// at DT/f with every step count scaled by f, so each level simulates the same time.
#pragma once

#include "ir/Scene.h"

#include <optional>
#include <string>

namespace vbox::study {

/// The scene at DT/`factor`: SET DT values divided, CYC counts and step-counted intervals
/// (HIS, SET SAVE/PRINT/PS/VTK) multiplied; IMPLE runs end at a wall displacement and need
/// no change. Appends an EXP of every particle to `finalExport` (x y r) after the last run.
/// The analyses are cleared so the passes run again. Empty, with `why`, when the scene's time
/// step cannot be scaled (SET FRAC chooses DT at run time; no SET DT).
std::optional<ir::Scene> refineTimeStep(const ir::Scene &scene, std::int64_t factor,
                                        const std::string &finalExport, std::string &why);

} // namespace vbox::study
