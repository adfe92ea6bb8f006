// TimeStepRefinement: the Scene IR transform of `vboxc --study dt` (issue 6): the same scene
// at DT/f with every step count scaled by f, so each level simulates the same time.
#pragma once

#include "ir/Scene.h"

#include <optional>
#include <string>

namespace vbox::study {

/// What the study adds to every level to read its result back.
struct StudyProbes {
  std::string finalExport;          ///< EXP of every particle (x y r) after the last run
  int residualHistory = 0;          ///< HIST ID of the energy residual (hist_<id>.csv)
  std::int64_t residualInterval = 1; ///< its interval at DT, in steps (times factor per level)
};

/// The probes for `scene`: a HIST ID no HIST of the script uses, and an interval giving about
/// 50 records over its CYC steps (100 steps when it has only IMPLE runs).
StudyProbes chooseProbes(const ir::Scene &scene, const std::string &finalExport);

/// The scene at DT/`factor`: SET DT values divided, CYC counts and step-counted intervals
/// (HIST, SET SAVE/PRINT/PS/VTK) multiplied; IMPLE runs end at a wall displacement and need
/// no change. Adds the probes: the residual HIST before the first run, the EXP after the
/// last. The analyses are left empty so the passes run again. Empty, with `why`, when the
/// scene's time step cannot be scaled (SET FRAC chooses DT at run time; no SET DT).
std::optional<ir::Scene> refineTimeStep(const ir::Scene &scene, std::int64_t factor,
                                        const StudyProbes &probes, std::string &why);

} // namespace vbox::study
