// Analyses: what the Scene IR passes find out about a program, per run phase and overall
// (ARCHITECTURE.md §1): the feature set, the material table and the checker's stability estimate.
// Codegen turns these into the kernels' constant config; --emit-scene prints them.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace vbox::ir {

enum class ContactModel { Linear, Hertz };
const char *contactModelName(ContactModel model);

/// Which physics and outputs a phase (or the whole program) may use. Conservative: a
/// feature is false only when the program certainly does not use it.
struct FeatureSet {
  bool linear = false, hertz = false;               // contact models present
  bool parallelBonds = false, contactBonds = false; // bond kinds that may exist
  int walls = 0;                                    // walls present (-1: unknown, restored)
  bool movingWalls = false;
  bool fixedParticles = false;      // some FIX component may be in force
  bool prescribedVelocity = false;  // fixed components with an INI velocity: moving base
  bool gravity = false;
  bool diskMass = false, sphereMass = false; // SET DISK on / off
  bool damping = false;  // DAMP may be non-zero
  bool friction = false; // particle or wall FRIC may be non-zero
  bool fracTimeStep = false;
  bool restored = false; // state comes from a checkpoint: every feature it might hold
  // outputs
  bool printOutput = false, psOutput = false, vtkOutput = false, savOutput = false;
  bool exportFile = false, saveFile = false, history = false, plot = false;

  FeatureSet &operator|=(const FeatureSet &other);
  /// One line, stable order: `hertz gravity walls=3 moving-walls sphere-mass ...`.
  std::string str() const;
};

enum class MaterialParam {
#define MATERIAL_PARAM(Name, Key, Unit) Name,
#include "ir/MaterialParams.def"
};
inline constexpr std::size_t kMaterialParamCount = 8;
const char *materialParamName(MaterialParam param);

/// One parameter across every particle of a phase.
struct ParamState {
  enum Kind { Unset, Uniform, Varying } kind = Unset;
  double value = 0; // Uniform
};

/// Uniform parameters become kernel constants; varying ones stay per-particle arrays.
struct MaterialTable {
  std::array<ParamState, kMaterialParamCount> params{};
  const ParamState &operator[](MaterialParam p) const { return params[static_cast<std::size_t>(p)]; }
  ParamState &operator[](MaterialParam p) { return params[static_cast<std::size_t>(p)]; }
  /// `density=2500 fric=0.3 damp=0.4 kn=unset ... shear=2.9e+09 poiss=0.2 model=hertz`.
  std::string str() const;
};

/// The time step a phase runs with: SET DT, or SET FRAC f times the running estimate.
struct TimeStep {
  enum Kind { Unset, Fixed, Frac } kind = Unset;
  double value = 0; // s (Fixed) or f (Frac)
};

/// A moving wall at the checked time step (stability::classifyWallSpeed): how far it
/// advances per step against the smallest radius present.
struct WallSpeedCheck {
  int wall = 0;
  double travelPerStep = 0; // m
  double minRadius = 0;     // m
  enum Verdict { Stable, Warned, Refused } verdict = Stable;
};

/// The checker's time-step check of one run (frontend/CheckTimeStep.cpp), the one stability
/// estimate of the program: the a-priori estimate of runtime/stability, with particles whose
/// places are known (RES, LOAD) the stricter of it and their pack's real contacts.
struct StabilitySummary {
  bool estimated = false;
  double critical = 0; // s, estimated divergence limit
  double safeStep = 0; // s
  std::optional<double> dt; // s, the step checked: SET DT or the checkpoint's
  enum Verdict { Stable, Warned, Refused, Unknown } verdict = Unknown;
  std::string reason; // what limits it, or why no estimate exists
  std::vector<WallSpeedCheck> walls;
};

struct Phase {
  std::size_t op = 0; // index of the run op in Scene::ops
  TimeStep dt;
  double gx = 0, gy = 0; // gravity, m/s²
  bool gravityKnown = true; // false after RES of a checkpoint not read, until SET GRAVITY
  FeatureSet features;
  MaterialTable materials;
  StabilitySummary stability;
};

} // namespace vbox::ir
