//===- CheckerImpl.h - the checker's program state (internal) -------------===//
// Shared by Checker.cpp (commands, in order), CheckRange.cpp (RANGE terms and
// {..} expressions) and CheckTimeStep.cpp (materials and the time step).
#pragma once

#include "Checker.h"

#include "io/SavFormat.h"
#include "stability/PackTimeStep.h"

#include <limits>
#include <set>
#include <tuple>
#include <unordered_map>

namespace vbox {

/// A material property over a population: which values it may hold.
/// `maybeUnset` stays true until a PROP that certainly reaches every particle sets it.
struct PossibleValue {
  bool maybeUnset = true;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  bool everSet() const { return lo <= hi; }
  void assign(double v, bool certain) {
    if (certain) {
      lo = hi = v;
      maybeUnset = false;
    } else {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
};

/// Particles made by one GEN, BALL, GLINE or LOAD.
struct Population {
  const Command *origin = nullptr;
  std::vector<double> radii;          // the distinct radii (LOAD: smallest and largest)
  double yLow = 0, yHigh = 0;         // the region the particles start in
  std::set<std::string> groups;       // lower-case names its particles may carry ("" = none)
  bool anyGroup = false;              // too many names to follow: may carry any group
  static constexpr size_t kMaxTrackedGroups = 64; // keeps a script of many groups linear
  PossibleValue density, shear, poiss, kn, ks, fric, ebmod, gbmod, damp;
  bool maybeHertz = false, maybeLinear = false, modelMaybeUnset = true, maybeContactBond = false;
  bool reportedMissing = false;
  bool merged = false; // joined into another population; skipped everywhere
  size_t mergedInto = 0; // when merged: the population it joined
  size_t family = 0;     // the population (GEN, BALL, LOAD, RES) its particles came from
  bool splitPart = false; // a RANGE split it from the rest of its family
  std::optional<size_t> splitFrom; // the population it was split from
};

/// What a population still lacks for a run ("DENSITY", ...), or null when complete.
const char *missingMaterial(const Population &pop);
/// Whether a RANGE may reach some particles of `pop`, and whether it certainly reaches all.
void rangeReach(const Population &pop, const std::optional<RangeExpr> &range, bool &may, bool &all);

struct BoxBounds {
  double left, right, bottom, top;
  const BoxCmd *command;
};

class Checker {
public:
  Checker(Program &program, SourceManager &sm, DiagnosticsEngine &diags, const CheckOptions &options,
          ProgramFacts &facts);
  void run();

  // CheckRange.cpp
  /// Checks a RANGE and marks its groups used.
  void checkRange(const RangeExpr &range);
  /// The value of a coordinate now, if known ({top} is known only at run time).
  std::optional<double> evaluate(const Coord &c, bool report);
  /// Checks an interval by the runtime's rule (validateInterval); `axis` is "x" or "y".
  void checkInterval(const IntervalExpr &iv, const char *axis);

  // CheckTimeStep.cpp
  void applyMaterial(const PropCmd &p);
  void checkRunPhase(const Command &run);

private:
  void checkCommand(const Command &c);
  void checkLoad(const LoadCmd &c);
  /// Where in LOAD file `file` the shared reader's error points.
  SourceLoc dataFileLoc(FileId file, const InputError &err) const;
  void checkRestore(const RestoreCmd &c);
  /// The checkpoint's particles as a population of known materials, and its pack and DT.
  io::IoStatus restoredParticles(const RestoreCmd &c, const io::Checkpoint &checkpoint, const std::string &path);
  /// The checkpoint's intact bonds (a contact bond marks `pop` maybeContactBond).
  io::IoStatus restoredBonds(const io::Checkpoint &checkpoint, const std::string &path, size_t particles,
                             std::vector<stability::PackBond> &out, Population &pop);
  /// The checkpoint's walls replace the script's.
  io::IoStatus restoredWalls(const io::Checkpoint &checkpoint, const std::string &path);
  bool restoredParticles_ = false;
  void checkBox(const BoxCmd &c);
  void checkWall(const WallCmd &c);
  void checkBall(const BallCmd &c);
  void checkGen(const GenCmd &c);
  void checkGline(const GlineCmd &c);
  void checkSet(const SetCmd &c);
  void checkProp(const PropCmd &c);
  void checkImple(const ImpleCmd &c);
  void checkHist(const HistCmd &c);
  void checkRunCommon(const Command &c);
  void finish();

  void positive(const std::optional<Num> &n, const char *what);
  void nonNegative(const std::optional<Num> &n, const char *what);
  void outputInterval(const std::optional<Num> &n, const char *what);
  void outputInterval(const std::optional<Int> &n, const char *what);
  void assignGroup(const Word &group, const Command &by);
  void addPopulation(Population p);
  std::optional<std::string> resolveFile(const Word &name, bool isCheckpoint);
  void checkWallInBox(const WallCmd &w);
  void checkGenInBox(const GenCmd &g);

  Program &program_;
  SourceManager &sm_;
  DiagnosticsEngine &diags_;
  const CheckOptions &options_;
  ProgramFacts &facts_;

  // Program state, in script order.
  const Command *startCommand_ = nullptr;
  bool properlyStarted_ = false;
  const Command *stopCommand_ = nullptr;
  bool reportedAfterStop_ = false;
  bool reportedNoDt_ = false;
  std::optional<BoxBounds> box_;
  struct WallState {
    const WallCmd *created = nullptr;
    bool velocityKnown = true;
    double xv = 0, yv = 0;
    double kn = 0, ks = 0, fric = 0;
    const WallCmd *velocitySetBy = nullptr; // the last WALL command giving XV or YV
    std::vector<stability::PackWall> segments; // where it stands (NODES, or the checkpoint's)
    bool restored = false;                     // from a RES checkpoint's wall table
    std::optional<std::tuple<double, double, double>> reportedSpeed; // speed, DT, radius
  };
  std::map<int64_t, WallState> walls_;
  std::unordered_map<int64_t, const BallCmd *> balls_;
  struct GroupState {
    std::string spelling;
    const Command *firstAssigned = nullptr;
    SourceRange range;
    bool used = false;
    bool fromFile = false;
    /// Written into a checkpoint (SAVE, SET SAVE, IMPLE SAVE): the script that resumes from
    /// it selects by it (push.py's ball_rand after RES), so it is not unused.
    bool inCheckpoint = false;
  };
  std::unordered_map<std::string, GroupState> groups_;
  std::vector<std::string> groupOrder_;
  bool allGroupsUsed_ = false; // EXP ... GROUP writes every group
  bool savesCheckpoints_ = false; // SET SAVE interval > 0: runs write checkpoints
  size_t groupsInCheckpoint_ = 0; // groupOrder_[0, this) are in a checkpoint
  void groupsGoToCheckpoint();
  std::unordered_map<int64_t, const HistCmd *> hists_;
  /// Every population ever made, indices stable; merged ones are marked, not erased.
  std::vector<Population> populations_;
  /// Populations in the same state are one (keeps the checker linear in script size):
  /// the live population of each signature, and the live ones that may carry each group.
  std::unordered_map<std::string, size_t> populationIndex_;
  std::unordered_map<std::string, std::vector<size_t>> populationsByGroup_;
  std::vector<size_t> anyGroupPopulations_;
  std::vector<size_t> livePopulations_; // may hold merged ones until compacted
  const std::vector<size_t> &compactLive(std::vector<size_t> &list) const;
  bool populationsChanged_ = true; // since the last run phase
  void indexPopulation(size_t i);
  void assignMaterial(Population &pop, size_t i, const PropCmd &p, bool certain);
  std::vector<size_t> rangeCandidates(const std::optional<RangeExpr> &sel);
  /// Splits so far; beyond the cap a RANGE widens a population's values instead (still
  /// conservative), which keeps the checker linear in the script's size.
  size_t splitParts_ = 0;
  std::set<std::pair<const Command *, std::string>> missingReported_; // err_material_missing given
  static constexpr size_t kMaxSplitParts = 16;
  void joinPopulation(size_t into, size_t from);
  double pileTop_ = -std::numeric_limits<double>::infinity();
  double pileBottom_ = std::numeric_limits<double>::infinity();
  double fastestSpeed_ = 0; // m/s: walls, INI and PROP velocities
  std::optional<double> dt_, frac_;
  SourceRange dtRange_;
  bool diskMasses_ = true;
  double gravity_ = 0;
  struct PendingOutput {
    const char *key;
    int64_t interval;
    SourceRange range;
  };
  std::vector<PendingOutput> pendingOutputs_;
  std::vector<const WallCmd *> wallsAwaitingBox_;
  std::vector<const GenCmd *> gensAwaitingBox_;
  std::optional<std::pair<double, double>> lastReportedStep_;
  /// Particles whose places are known (a LOAD file, a checkpoint): their real contacts bound
  /// every later run's time step too (stability::estimatePack).
  struct StartingPack {
    size_t population = 0; // made by this LOAD or RES (follow mergedInto)
    std::vector<double> x, y, r;
    /// RES: each particle's material as the checkpoint holds it, used while the population's
    /// value of that property is still the one restored (`restoredValues`); after a PROP that
    /// may have changed it, its conservative extreme applies, as for a LOAD file.
    bool restored = false;
    std::vector<uint8_t> hertz;
    std::vector<double> density, kn, ks, shear, poiss, fric, damp;
    Population restoredValues;
    std::vector<stability::PackBond> bonds; // intact, rows of this pack
  };
  std::vector<StartingPack> startingPacks_;
  stability::HertzWallMode hertzWallMode_ = stability::HertzWallMode::A; // the checkpoint's
  /// The starting packs with the materials they hold now (`preferHertz` picks the model of
  /// a population that may be either; both are tried).
  stability::PackInput packInput(bool preferHertz) const;
  /// Updates packInput_/packEstimate_ (the stricter model choice) when the packs' populations,
  /// the walls or the mass convention changed since the last run.
  void estimateStartingPacks();
  std::string packKey_;
  stability::PackInput packInput_;
  stability::PackEstimate packEstimate_;
  size_t livePopulation(size_t i) const;
  /// The live populations holding the particles of `family` (split parts, merged ones).
  std::vector<size_t> familyMembers(size_t family) const;
  /// What any particle of `family` may hold: each value's range over its members.
  Population familyValues(size_t family) const;
  void checkWallSpeeds(const Command &run, std::optional<double> dt, RunPhaseFacts &phase);
  std::optional<stability::SceneInput> lastScene_;
  std::optional<RunPhaseFacts> lastPhase_;
  unsigned wallsVersion_ = 0, lastWallsVersion_ = 0; // bumped by every WALL command
  double lastGravity_ = 0, lastSpeed_ = 0;
  stability::SceneEstimate lastEstimate_;
};

} // namespace vbox
