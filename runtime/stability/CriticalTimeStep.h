// Critical time step estimates for the leapfrog DEM cycle (PHYSICS.md §1.3, §4, §5, §9).
//
// Pure functions with no engine types, shared by three callers:
//  * the checker (`vboxc --check`) and the Scene IR stability analysis call estimateScene()
//    once per run phase, BEFORE anything runs, and classifyTimeStep() on the script's DT;
//  * the engine's `SET FRAC` and instability guard accumulate real contact stiffnesses with
//    addContactStiffness() and take particleCriticalStep() per particle.
// Units: SI (m, kg, s, N, Pa); stiffness in N/m, rotational stiffness in N·m/rad.
// docs/stability.md explains the load model and records the LAMMPS calibration.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace vbox::stability {

// ---------------------------------------------------------------- particles (§1.3)

/// `SET disk on`: disc of unit thickness, m = ρπR², I = ½mR².
/// `SET disk off`: sphere, m = ⁴⁄₃πR³ρ, I = ⅖mR².
enum class MassConvention { Disk, Sphere };

struct MassProperties {
  double mass;    // kg
  double inertia; // kg·m²
};

MassProperties particleMass(double radius, double density, MassConvention convention);

// ---------------------------------------------------------------- Rayleigh (§9)

/// Δt_R = πR√(ρ/G) / (0.1631ν + 0.8766). Sees the density only, never the mass convention,
/// so it cannot tell disc from sphere masses; reported for information.
double rayleighTimeStep(double radius, double density, double shearModulus, double poisson);

// ---------------------------------------------------------------- linear model (§4)

/// Two ball springs in series, kA·kB/(kA+kB); 0 if either spring is 0 (a zero-stiffness
/// wall, as in `BOX ... kn=0e10`, carries no force).
double seriesStiffness(double kA, double kB);

// ---------------------------------------------------------------- Hertz-Mindlin (§5)

/// Ball-wall Hertz overlap convention (PHYSICS §5.3). A: manual formula with R̃ = R (default);
/// B: mirror ball, U = 2δ; C: PFC 5+, R_eff = 2R.
enum class HertzWallMode { A, B, C };

/// A Hertz contact reduced to F_n = hn·δ^{3/2} in the overlap δ the engine measures, and the
/// R̃, ⟨G⟩, ⟨ν⟩ that enter the Mindlin shear stiffness.
struct HertzContact {
  double hn;     // N/m^1.5
  double rTilde; // m
  double shear;  // Pa
  double poiss;
};

/// h_n = 2⟨G⟩√(2R̃) / (3(1−⟨ν⟩)).
double hertzNormalCoefficient(double rTilde, double shear, double poiss);
/// PFC 4.0 mixing: R̃ = 2R_AR_B/(R_A+R_B), arithmetic means of G and ν.
HertzContact hertzBallBall(double radiusA, double shearA, double poissA, double radiusB,
                           double shearB, double poissB);
/// Ball-wall with the ball's own G, ν (wall KN/KS are ignored by the Hertz model).
HertzContact hertzBallWall(double radius, double shear, double poiss,
                           HertzWallMode mode = HertzWallMode::A);
/// Overlap that carries normal force fn: (fn/hn)^{2/3}.
double hertzOverlapAtForce(const HertzContact& c, double normalForce);
/// Tangent normal stiffness 1.5·hn·δ^{1/2} (what the time step needs, not the secant K^n).
double hertzTangentNormalStiffness(const HertzContact& c, double overlap);
/// Mindlin shear stiffness 2(3⟨G⟩²(1−⟨ν⟩)R̃)^{1/3}/(2−⟨ν⟩)·|F_n|^{1/3}.
double hertzShearStiffness(const HertzContact& c, double normalForce);
/// Johnson's largest overlap of a free Hertz impact at approach speed v with effective mass m:
/// δ_max = (5mv²/(4h_n))^{2/5}.
double hertzImpactOverlap(const HertzContact& c, double mass, double speed);

// ---------------------------------------------------------------- per particle (§9)

/// Running stiffness sums of one particle, PFC 4.0 style: k_tran = Σ(k_n + k_s) and
/// k_rot = Σ k_s·ℓ² over its contacts (ℓ = lever arm from centre to contact point), plus
/// the bond springs k̄_nA, k̄_sA in k_tran and k̄_nI in k_rot.
struct StiffnessSum {
  double kTran = 0.0; // N/m
  double kRot = 0.0;  // N·m/rad
};

/// Adds one contact (or bond) to a particle's sums: kTran += kn + ks, kRot += ks·lever² +
/// kBend.
void addContactStiffness(StiffnessSum& sum, double kn, double ks, double lever,
                         double kBend = 0.0);

/// PFC critical step of one particle: min(√(m/k_tran), √(I/k_rot)); +inf with no stiffness.
/// This is the quantity `SET FRAC f` multiplies (DT = f·min over particles).
double particleCriticalStep(double mass, double inertia, const StiffnessSum& sum);

/// Cundall local damping (`DAMP α`, PHYSICS §6) amplifies the force by (1+α) whenever it
/// opposes the velocity, which is always the case in the fastest (two-step) mode, so it
/// lowers the limit by 1/√(1+α): 0.845 at α = 0.4 (bisection of the damped 1-DOF leapfrog
/// oscillator agrees to 4 digits). A linear-stability bound: in packs whose contacts can
/// open, our engine shows a bounded two-step rattle beyond it instead (docs/stability.md §4).
double localDampingFactor(double alpha);

/// Network factors: the leapfrog cycle of an undamped spring network is stable for
/// Δt < 2/ω_max. Gershgorin gives ω_max² ≤ 2·max(k_tran/m) for like neighbours, so
/// √2·√(m/k_tran) is a guaranteed bound; it is exact for a pair or a 1D chain and met by a
/// uniformly loaded frictional lattice. Frictionless triangular lattices and settled gravity
/// piles diverge at about 2·√(m/k_tran) (LAMMPS bisection, docs/stability.md).
inline constexpr double kGuaranteedFactor = 1.4142135623730951;
inline constexpr double kPackFactor = 2.0;

// ---------------------------------------------------------------- scene estimate (§9, §12 V10)

enum class ContactModel { Linear, Hertz };

/// One distinct particle material present in a run phase (a GEN/BALL/LOAD population with
/// its PROP values). Linear uses kn, ks; Hertz uses shear, poiss.
struct MaterialKind {
  ContactModel model = ContactModel::Linear;
  double density = 0.0; // kg/m³
  double kn = 0.0;      // N/m, linear
  double ks = 0.0;      // N/m, linear
  double shear = 0.0;   // Pa, Hertz
  double poiss = 0.0;   // Hertz
  double radius = 0.0;  // m; give the smallest radius of a population
  double fric = 0.0;    // 0: shear springs slip at zero force and add no stiffness
  double damp = 0.0;    // local damping α
  double bondEbmod = 0.0; // Pa, elastic bond (0: no bond)
  double bondGbmod = 0.0; // Pa
  bool contactBond = false; // n_bond/s_bond: the shear spring sticks whatever fric is
};

struct WallKind {
  double kn = 0.0; // N/m (ignored by Hertz, PHYSICS §5.2)
  double ks = 0.0;
  double fric = 0.0;
};

/// What loads the contacts before the run. Hertz stiffness grows with force (k ∝ F^{1/3}), so
/// the estimate needs the force the most loaded particles carry.
struct SceneLoad {
  double gravity = 0.0;    // |g|, m/s²
  double pileHeight = 0.0; // m of packed particles above the lowest ones (GEN/LOAD region height)
  double packing = 0.85;   // 2D area fraction of a settled random pack
  double impactSpeed = 0.0; // m/s: fastest approach (moving wall, INI/PROP velocities)
  double overlapRatio = 0.0; // pre-existing overlap / radius (LOAD files, dense GEN)
};

struct SceneInput {
  std::vector<MaterialKind> kinds;
  std::vector<WallKind> walls;
  MassConvention mass = MassConvention::Disk;
  HertzWallMode hertzWall = HertzWallMode::A;
  SceneLoad load;
  /// Contacts per particle assumed to carry the load: about 4 in a settled 2D pack.
  int coordination = 4;
};

enum class StepLimit { Translation, Rotation, None };

struct SceneEstimate {
  double critical = 0.0;  // s, expected divergence limit: kPackFactor·pfcStep·dampingFactor
  double safeStep = 0.0;  // s, guaranteed bound: kGuaranteedFactor·pfcStep·dampingFactor
  double safeFraction = 0.0; // safeStep / critical
  double pfcStep = 0.0;   // s, PFC min(√(m/k_tran), √(I/k_rot)) of the limiting kind, undamped
  double dampingFactor = 1.0; // localDampingFactor of the limiting kind
  double rayleigh = 0.0;  // s, min Δt_R over Hertz kinds (0 if none); information only
  std::size_t kind = 0;   // index into SceneInput::kinds that sets the limit
  StepLimit limit = StepLimit::None;
  double loadFactor = 0.0;   // contact force of that kind / its own weight
  double contactForce = 0.0; // N, per contact, that kind
  double kTran = 0.0;        // N/m, that kind's sum
  double kRot = 0.0;         // N·m/rad
  std::string label;  // "60 m Hertz disks (disc masses are 80x lighter than spheres)"
  std::string reason; // label + how the limit arises: contacts, load, stiffness, damping
};

/// Mean normal force per contact on a particle of `kind` at the bottom of the pile, in N.
/// Vertical stress at depth H is σ = φ·g·H·max_k(m_k/πR_k²) (the heaviest material per area,
/// so a light particle buried under heavy ones is loaded by their weight); Love–Weber
/// averaging over Z contacts of a particle of radius R gives f̄ = 2πRσ/(Zφ); its own weight
/// is added so a single resting particle still loads its support.
double pileContactForce(const SceneInput& scene, std::size_t kind);

/// The a-priori estimate for one run phase. Each kind is paired with its stiffest partner
/// (itself, another kind, a wall) and given `coordination` such contacts at the pile force,
/// or the impact or initial overlap if larger. Returns +inf critical if nothing is stiff
/// (no contacts can carry force).
SceneEstimate estimateScene(const SceneInput& scene);

/// Contacts present in a given particle set (a LOAD file, a checkpoint): what the a-priori
/// estimate needs when particles start in contact.
struct PackStatistics {
  std::size_t particles = 0;
  std::size_t contacts = 0;       // pairs with d < rA + rB
  double maxOverlapRatio = 0.0;   // max over contacts of U / min(rA, rB) → SceneLoad::overlapRatio
  double meanCoordination = 0.0;  // 2·contacts / particles
  int maxCoordination = 0;        // → SceneInput::coordination when above the default
};

/// A touching pair i < j of a particle set and its overlap rA + rB − d > 0, in m.
struct TouchingPair {
  std::size_t i = 0, j = 0;
  double overlap = 0.0;
};

/// Every touching pair, found with a uniform grid of cell 2·r_max (O(n log n)).
std::vector<TouchingPair> touchingPairs(const double* x, const double* y, const double* radius,
                                        std::size_t n);

/// The statistics of touchingPairs().
PackStatistics packStatistics(const double* x, const double* y, const double* radius,
                              std::size_t n);

/// Folds a starting pack into the scene: coordination ≥ its largest, overlapRatio ≥ its
/// largest (what the checker and the Scene IR do for LOAD and RES).
void applyPackStatistics(SceneInput& scene, const PackStatistics& pack);

/// Three significant digits ("0.0225"), as the reasons print times and factors.
std::string formatSeconds(double t);
/// "DAMP 0.4 lowers the limit by 0.845", the reasons' note on local damping.
std::string dampingReason(double damp, double factor);

enum class Verdict { Stable, Warned, Refused };

/// A moving wall advances speed·dt per step. Refused when that reaches the smallest radius:
/// a particle centre can then cross to the wall's passive side in one step and be lost
/// through a one-sided wall (PHYSICS §3.2). Warned above a tenth of it: each step then adds
/// more than 0.1 R of overlap at once. The stiffening itself is in SceneLoad::impactSpeed.
Verdict classifyWallSpeed(double speed, double dt, double minRadius);
/// The warned threshold of classifyWallSpeed: a wall advancing this fraction of the smallest
/// radius per step. `SET FRAC` keeps its time step at or below it.
inline constexpr double kWallTravelWarnFraction = 0.1;
/// The largest DT at which a wall moving at `speed` stays within kWallTravelWarnFraction of
/// `minRadius` per step; +inf for a wall at rest.
double wallSpeedTimeStep(double speed, double minRadius);

/// How deep a wall moving at `speed` drives into a resting particle: Johnson's free impact with
/// the particle's full mass (the wall does not recoil), Hertz δ = (5mv²/(4h_n))^{2/5} with the
/// scene's wall option, linear δ = v·√(m/k) with k = series(kn, wall kn); the kind it drives
/// deepest relative to its radius (none without a contact law: a linear wall of kn 0). A
/// particle backed by a pack is driven deeper still (measured: about twice as deep).
struct WallImpact {
  double overlapRatio = 0.0; // δ / R
  double radius = 0.0;       // m, of that kind
};
WallImpact wallImpact(const SceneInput& scene, const WallKind& wall, double speed);
/// Refused past half a radius: a particle backed by the pack then reaches the wall's line, and
/// the wall leaves it on its passive side (PHYSICS §3.2) whatever DT (fast_wall*.py: 0.51 R
/// free keeps every particle, 0.56 R loses 3 of 75 through the wall). Warned past a quarter,
/// where backed contacts pass R/2 (the guard's deep contacts, outside the contact law).
Verdict classifyWallImpact(const WallImpact& impact);
inline constexpr double kWallImpactRefuseRatio = 0.5;
inline constexpr double kWallImpactWarnRatio = 0.25;

/// Refused above `critical`, warned above `safeStep`, else stable.
Verdict classifyTimeStep(double dt, const SceneEstimate& estimate);

/// The largest one-significant-digit value d × 10^k not above `step` (for SET DT advice).
double roundStepDown(double step);

/// A time-step check ready for a diagnostic.
struct TimeStepAdvice {
  Verdict verdict = Verdict::Stable;
  SceneEstimate estimate;
  double suggestedDt = 0.0; // roundStepDown(safeStep)
  /// Empty when stable, else e.g. "DT 0.05 s exceeds the critical time step 0.0225 s of 60 m
  /// Hertz disks (disc masses are 80x lighter than spheres); use SET DT 0.01 or SET disk off".
  std::string message;
};

/// classifyTimeStep with the message; suggests `SET disk off` when the limit comes from
/// disc masses and sphere masses would make DT stable.
TimeStepAdvice adviseTimeStep(const SceneInput& scene, double dt);

} // namespace vbox::stability
