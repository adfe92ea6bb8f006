// Scene: the Scene IR, the checked VBOX program in resolved form (ARCHITECTURE.md §1): an
// ordered list of typed ops (SceneOps.def), every value in SI units, every group name an
// index into the scene's group table, defaults filled in; plus the analyses' results
// (Analyses.h), filled by the passes of Passes.h.
#pragma once

#include "ir/Analyses.h"
#include "ir/Issue.h"
#include "ir/Value.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace vbox::ir {

/// Half-open interval [lo, hi) of one coordinate, metres (the Selector's rule).
struct Range {
  Value lo, hi;
  friend bool operator==(const Range &, const Range &) = default;
};

/// Group index meaning "in no group".
inline constexpr int kNoGroup = -1;

/// One RANGE term (LANGUAGE.md §6), joined to the terms on its left.
struct SelectorTerm {
  enum class Kind { Box, Quad, Ellipse, Group } kind = Kind::Box;
  enum class Join { And, Or } join = Join::And; // ignored for the first term
  std::optional<Range> x, y;                     // Box: one or both
  std::array<double, 4> qx{}, qy{};              // Quad, counter-clockwise
  double ex = 0, ey = 0, ea = 0, eb = 0;         // Ellipse centre and semi-axes
  int group = kNoGroup;                          // Group
};

/// A resolved RANGE; no terms selects every particle.
struct Selector {
  std::vector<SelectorTerm> terms;
  bool all() const { return terms.empty(); }
  /// Exactly one GROUP term: the group index, else kNoGroup.
  int onlyGroup() const;
};

/// FIX/FREE components, as a bit mask.
enum Axis : unsigned { kAxisX = 1, kAxisY = 2, kAxisSpin = 4 };

enum class HistQuantity { Step, Time, Kinetic, Bonds, Residual, WallXForce, WallYForce, WallXDisp, WallYDisp };
const char *histQuantityName(HistQuantity quantity);
inline bool isWallQuantity(HistQuantity q) { return q >= HistQuantity::WallXForce; }

// Defaults the builder fills in where the script is silent (LANGUAGE.md §3-§5).
inline constexpr double kDefaultGlineCratio = 1.0;
inline constexpr double kDefaultBondTolerate = 1e-6; // m
inline constexpr double kDefaultBondRext = 1.0;
inline constexpr int kDefaultColour = 0;

struct StartSceneOp {};
/// What a RES checkpoint held when vboxc read it (ir/RestoredState.h): the values and features
/// its world starts the next run with. The program reads the file again at run time; if it
/// differs then, the kernels' run-time checks fall back to the generic ones.
struct RestoredState {
  std::size_t particles = 0;
  /// Per MaterialParam, its distinct values over the particles (model: 0 linear, 1 Hertz);
  /// at most two are kept, as two already make a parameter varying.
  std::array<std::vector<double>, kMaterialParamCount> values;
  bool parallelBonds = false, contactBonds = false; // intact bonds of each kind
  unsigned fixedAxes = 0;                             // kAxis* bits some particle has fixed
  struct Wall {
    int id = 0;
    double xv = 0, yv = 0, fric = 0;
  };
  std::vector<Wall> walls;
  double gx = 0, gy = 0; // m/s²
  bool disk = true;      // SET DISK in force
};
struct RestoreOp {
  std::string path;
  std::optional<RestoredState> state; // empty: not read at compile time (every feature assumed)
};
struct LoadOp {
  std::string path;
  double scale = 1.0;
  std::optional<Range> x, y; // window; absent: no limit
};
struct SetBoxOp {
  double left = 0, right = 0, bottom = 0, height = 0;
  double kn = 0, ks = 0, fric = 0;
};
struct CreateWallOp {
  int id = 0;
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0; // pushes on the left of node1 -> node2
  double kn = 0, ks = 0, fric = 0;
  int colour = kDefaultColour;
};
struct ModifyWallOp {
  int id = 0;
  std::optional<double> xv, yv, fric, kn, ks;
  std::optional<int> colour;
};
struct CreateBallOp {
  int id = 0;
  double x = 0, y = 0, radius = 0;
  int colour = kDefaultColour;
  int group = kNoGroup;
};
struct GenerateOp {
  std::int64_t requested = 0; // the run-time count placed may be smaller (region full)
  std::vector<double> radii;  // drawn with equal chance
  Range x, y;
  int colour = kDefaultColour;
  int group = kNoGroup;
};
struct GenerateLineOp {
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0, radius = 0;
  std::optional<double> kn, ks, fric;
  int colour = kDefaultColour;
  int group = kNoGroup;
  double cratio = kDefaultGlineCratio;
};
/// PROP's material, colour and group keys; each sets only itself.
struct SetPropertiesOp {
  Selector selector;
  std::optional<double> density, fric, damp, kn, ks, shear, poiss;
  std::optional<ContactModel> model;
  std::optional<int> colour, group;
};
struct CreateBondsOp {
  enum class Kind { Parallel, Contact } kind = Kind::Parallel;
  Selector selector;
  double ebmod = 0, gbmod = 0, tstrength = 0, sstrength = 0; // Parallel: Pa
  double nbond = 0, sbond = 0;                               // Contact: N
  double tolerate = kDefaultBondTolerate, rext = kDefaultBondRext;
};
struct BreakBondsOp {
  Selector selector;
};
struct FixOp {
  unsigned axes = 0;
  Selector selector;
};
struct FreeOp {
  unsigned axes = 0;
  Selector selector;
};
struct SetVelocityOp {
  std::optional<double> xv, yv, spin;
  Selector selector;
};
struct DeleteOp {
  Selector selector;
};
struct ExportOp {
  std::string path;
  bool withGroup = false;
  Selector selector;
};
struct SetParamOp {
  enum class Key { Dt, Frac, Gravity, Disk, StepBar, SaveInterval, PrintInterval, PsInterval, VtkInterval, Seed };
  Key key = Key::Dt;
  double value = 0;  // Dt s, Frac, gx m/s², Disk 1 on / 0 off, steps (-1 off), seed
  double value2 = 0; // gy for Gravity
};
const char *setParamName(SetParamOp::Key key);
struct RunOp {
  std::int64_t steps = 0;
};
struct RunUntilWallMovedOp {
  int wall = 0;
  double xmove = 0, ymove = 0; // m; the run ends when the wall has moved this far
  std::optional<double> save, print, ps, vtk; // output intervals in wall displacement, m
};
struct SaveOp {
  std::string path;
};
struct HistoryOp {
  int id = 0;
  std::int64_t interval = 1; // steps
  HistQuantity quantity = HistQuantity::Step;
  int wall = 0; // for wall quantities
};
struct PlotOp {
  int yId = 0, xId = 0;
};
struct StopOp {};

enum class OpKind {
#define SCENE_OP(Name, Mnemonic) Name,
#include "ir/SceneOps.def"
};
const char *opMnemonic(OpKind kind);

#define SCENE_OP(Name, Mnemonic) , Name##Op
/// Alternative 0 is unused (a default-constructed op the verifier rejects); the rest follow
/// SceneOps.def, so index() - 1 is the OpKind.
using OpPayload = std::variant<std::monostate
#include "ir/SceneOps.def"
                               >;

struct Op {
  Location loc;
  OpPayload payload;

  bool valid() const { return payload.index() != 0; }
  OpKind kind() const { return static_cast<OpKind>(payload.index() - 1); }
  template <class T> const T *as() const { return std::get_if<T>(&payload); }
  template <class T> T *as() { return std::get_if<T>(&payload); }
};

/// Is this op a run phase (time steps are taken)?
inline bool isRun(const Op &op) {
  return op.as<RunOp>() || op.as<RunUntilWallMovedOp>();
}

struct Scene {
  std::string name;                // the script's file name, for messages and the printer
  std::vector<std::string> groups; // group table, as first written
  std::vector<Op> ops;
  /// The checker's time-step check of each run op, in order (filled by buildScene; empty for
  /// a scene built by hand): the stability-estimate pass gives each phase its own.
  std::vector<StabilitySummary> checkedTimeSteps;

  /// Analyses, filled by the passes (empty until they run).
  std::vector<Phase> phases;   // one per run op, in order
  FeatureSet features;         // union over the whole program
  bool analysed = false;

  template <class T> Op &add(T payload, Location loc = {}) {
    ops.push_back(Op{loc, OpPayload(std::move(payload))});
    return ops.back();
  }
  /// The index of `name` in the group table, adding it if new (case-insensitive match).
  int group(const std::string &name);
};

} // namespace vbox::ir
