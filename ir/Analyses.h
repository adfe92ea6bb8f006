// Analyses: what the Scene IR passes find out about a program, per run phase and overall
// (ARCHITECTURE.md §1): the feature set, the material table and the stability estimate.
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

/// A distinct material present at a phase, with the smallest radius carrying it: the
/// input of the stability estimate. `known` is false when any value is decided only at run
/// time (LOAD radii, a restored checkpoint).
struct MaterialKind {
  bool known = false;
  ContactModel model = ContactModel::Linear;
  double density = 0, kn = 0, ks = 0, shear = 0, poiss = 0, fric = 0;
  double minRadius = 0; // m
  bool parallelBond = false, contactBond = false;
  double ebmod = 0, gbmod = 0; // Pa, for the bond springs
};

/// The time step a phase runs with: SET DT, or SET FRAC f times the running estimate.
struct TimeStep {
  enum Kind { Unset, Fixed, Frac } kind = Unset;
  double value = 0; // s (Fixed) or f (Frac)
};

struct StabilitySummary {
  bool estimated = false;
  double critical = 0; // s, estimated divergence limit
  double safeStep = 0; // s
  enum Verdict { Stable, Warned, Refused, Unknown } verdict = Unknown;
  std::string reason; // what limits it, or why no estimate exists
};

/// A wall's contact parameters at a phase (the stability estimate pairs them with kinds).
struct WallMaterial {
  double kn = 0, ks = 0, fric = 0;
};

struct Phase {
  std::size_t op = 0; // index of the run op in Scene::ops
  TimeStep dt;
  double gx = 0, gy = 0; // gravity, m/s²
  double gravity = 0;     // |g|, m/s²
  std::vector<WallMaterial> walls;
  FeatureSet features;
  MaterialTable materials;
  std::vector<MaterialKind> kinds;
  double pileHeight = 0; // m of generated particles (compile-time extent), 0 if unknown
  double maxSpeed = 0;   // m/s: fastest wall or prescribed velocity
  StabilitySummary stability;
};

} // namespace vbox::ir
