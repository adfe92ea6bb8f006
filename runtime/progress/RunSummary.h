// The end-of-run summary (ARCHITECTURE.md §5): one block on the terminal and data/summary.json.
#pragma once

#include "io/IoStatus.h"

#include <cstdint>
#include <string>

namespace vbox::progress {

struct RunSummary {
  std::string script;               ///< the script run
  std::uint64_t particles = 0;      ///< at the end
  std::uint64_t steps = 0;          ///< time steps run (this process; after RES counted from the checkpoint)
  std::uint64_t particleSteps = 0;  ///< sum over steps of the particles present (0: particles * steps)
  double simulatedTime = 0;         ///< s
  double dtMin = 0, dtMax = 0, dtLast = 0; ///< s, DT used (SET FRAC varies it; 0: no step ran); the
                                           ///< "time step" line, summary.json time_step_{min,max,last}_s
  double wallSeconds = 0;           ///< elapsed real time of the run
  unsigned threads = 1;
  std::uint64_t intactBonds = 0, brokenBonds = 0;
  std::uint64_t removedParticles = 0; ///< left the BOX
  double energyResidual = 0;          ///< |energy ledger residual| / work put in (the error estimate)
  /// Deep contacts the instability guard judged physical (vbox_deep_overlaps): how many, the
  /// deepest overlap / smaller radius, its step and particle id.
  std::uint64_t deepContacts = 0;
  double deepestOverlap = 0;
  std::uint64_t deepestStep = 0, deepestId = 0;
  std::uint64_t wallCrossings = 0; ///< particles a wall drove through itself (vbox_wall_crossings_get)
  int exitCode = 0;                   ///< TEAM.md: 0 done, 3 instability, 4 I/O; a stop by signal is 0 after its SAV
  std::string stopReason;             ///< "" when the script ran to STOP, else why it stopped
  /// After an instability the engine restores the last good state (saved as a checkpoint):
  /// its step, and true; particles, bonds and the energy residual are then of that state.
  bool restored = false;
  std::uint64_t restoredStep = 0;

  double particleStepsPerSecond() const;
};

/// The block printed at the end of a run, e.g.
///   particles          52310
///   steps              46000   (simulated 2300 s)
///   wall time          1:02:03   (2 threads)
///   particle-steps/s   6.46e+05
///   bonds              intact 150321, broken 2213
///   energy residual    3.1e-04
///   deep overlaps      312 contacts past R/2, deepest 0.62 R at step 640 (particle id 15214)
///                      (only when there are some)
///   wall crossings     16   (particles driven through a wall: lower DT or slow the wall)
///                      (only when there are some)
std::string formatSummary(const RunSummary &summary);

/// The same as JSON (keys: script, particles, steps, particle_steps, simulated_time_s,
/// wall_time_s, threads, particle_steps_per_s, bonds_intact, bonds_broken, removed_particles,
/// energy_residual, deep_contacts, deepest_overlap_ratio, deepest_overlap_step,
/// deepest_overlap_id, wall_crossings, exit_code, stop_reason), written atomically.
std::string summaryJson(const RunSummary &summary);
io::IoStatus writeSummaryJson(const RunSummary &summary, const std::string &path);

} // namespace vbox::progress
