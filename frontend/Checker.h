//===- Checker.h - the meaning of a parsed script (LANGUAGE.md §2, §9) ----===//
// checkProgram() walks the commands in order, tracking what exists (walls,
// groups, balls, histories, particle populations and their materials, DT, the
// BOX) and reports every error of LANGUAGE.md §9 in one pass, plus warnings for
// legal but suspicious scripts. It also estimates the critical time step of
// each run phase with vbox::stability (runtime/stability/CriticalTimeStep.h).
//
// For the Scene IR builder: when `ok` is true the AST obeys the invariants the
// checker enforces (every required value present and in range, walls created
// before use, groups assigned before use, DT set before the first run), and
// `facts` carries what the checker resolved. Units are SI throughout.
#pragma once

#include "Ast.h"
#include "Diagnostic.h"

#include "generate/LoadXyr.h"
#include "io/SavFormat.h"
#include "stability/CriticalTimeStep.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace vbox {

struct CheckOptions {
  /// Where relative LOAD/RES names are looked up; empty: the script's directory.
  std::string baseDirectory;
};

/// A wall as the checker saw it.
struct WallFacts {
  int64_t id = 0;
  const WallCmd *created = nullptr; // null when the wall comes from a RES checkpoint
  bool moves = false;               // some WALL command gives it a non-zero XV or YV
};

/// A LOAD file, read and checked.
struct LoadFacts {
  const LoadCmd *command = nullptr;
  std::string path;                 // as resolved (script directory + name)
  XyrParticles particles;           // as the runtime reads them: scaled and windowed
};

/// A RES checkpoint, read and checked by the runtime's reader (runtime/io/SavFormat.h).
struct RestoreFacts {
  const RestoreCmd *command = nullptr;
  std::string path;
  io::Checkpoint checkpoint; // as decoded, for the Scene IR's analyses (ir/RestoredState.h)
};

/// A moving wall at a run's DT (stability::classifyWallSpeed).
struct WallSpeedFacts {
  std::int64_t wall = 0;
  double travelPerStep = 0; // m: speed · DT
  double minRadius = 0;     // m: the smallest radius of the particles present
  stability::Verdict verdict = stability::Verdict::Stable;
};

/// One CYC or IMPLE and the time step it runs with.
struct RunPhaseFacts {
  const Command *command = nullptr;   // CycCmd or ImpleCmd
  std::optional<double> dt;           // s; SET DT or the checkpoint's; empty: SET FRAC or none
  std::optional<double> frac;         // SET FRAC in force
  bool diskMasses = true;             // SET DISK in force (on: m = ρπr²)
  /// The estimate, when the phase's materials are all known: the a-priori one, and with
  /// particles whose places are known (RES, LOAD) the stricter of it and their pack's.
  std::optional<stability::SceneEstimate> estimate;
  std::optional<stability::Verdict> verdict;
  std::vector<WallSpeedFacts> wallSpeeds; // walls with a known velocity, at dt
};

struct ProgramFacts {
  enum class Origin { Start, Restore, Load } origin = Origin::Start;
  bool restoredState = false;         // RES: walls, groups, materials come from the checkpoint
  std::map<int64_t, WallFacts> walls; // every wall the script creates or uses
  std::vector<std::string> groups;    // every group assigned, as first written
  std::vector<LoadFacts> loads;
  std::vector<RestoreFacts> restores;
  std::vector<RunPhaseFacts> phases;
  bool endsWithStop = false;
};

struct CheckedProgram {
  Program program;
  ProgramFacts facts;
  bool ok = false; // no errors in this script (parse or check)
};

/// Checks one parsed script. Files named by LOAD and RES are read through `sm`
/// (LOAD files are parsed and their errors reported at their own lines).
CheckedProgram checkProgram(Program program, SourceManager &sm, DiagnosticsEngine &diags,
                            const CheckOptions &options = {});

} // namespace vbox
