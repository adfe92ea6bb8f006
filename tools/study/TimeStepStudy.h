// TimeStepStudy: `vboxc --study dt script.py [--levels 3]` (issue 6, "error against run
// time"): the scene compiled and run at DT, DT/2, DT/4 ... (TimeStepRefinement), each level a
// separate program run into its own output directory; a table of run time, particle-steps/s,
// energy residual and the final state's difference from the finest run, and a PNG plot.
#pragma once

#include "ir/Issue.h"
#include "ir/Scene.h"

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace vbox::study {

struct StudyOptions {
  std::string study;         ///< --study: what to refine; "dt"
  unsigned levels = 3;       ///< --levels: DT, DT/2, ... DT/2^(levels-1)
  std::string dir = "study"; ///< --study-dir: level programs, outputs, table and plot
  unsigned jobs = 1;         ///< --study-jobs: threads of each level's program (-j)
  bool active() const { return !study.empty(); }
};

/// Registers --study, --levels, --study-dir and --study-jobs on the driver's command line.
void addStudyOptions(CLI::App &app, StudyOptions &options);

/// Runs the study of an analysed scene: prints the table, writes <dir>/study_dt.json (the
/// table) and <dir>/study_dt.png. Problems go to `issues`. Returns 0 when every level ran to
/// the end, else the first failing level's exit code (3: the instability guard stopped it).
int runStudy(const ir::Scene &scene, const StudyOptions &options, std::vector<ir::Issue> &issues);

} // namespace vbox::study
