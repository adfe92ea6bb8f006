// Critical time step of a starting pack whose particles are known (a RES checkpoint, a LOAD
// file) from its actual contacts, bonds and wall contacts (PHYSICS.md §9): per particle the
// PFC min(√(m/k_tran), √(I/k_rot)) of its real stiffness sums, the quantity the engine's
// running estimate (World::criticalTimeStep, `SET FRAC`) takes, with the factors of
// CriticalTimeStep.h. The a-priori estimate still covers what the pack does not show (impacts
// from moving walls, new contacts); withPack() takes the stricter of the two.
#pragma once

#include "stability/CriticalTimeStep.h"

#include <cstddef>
#include <limits>
#include <vector>

namespace vbox::stability {

/// One particle of the pack with the material it holds (or, where a script may have changed
/// it, the conservative extreme: lightest density, stiffest moduli, highest friction).
struct PackParticle {
  double x = 0.0, y = 0.0, radius = 0.0; // m
  double mass = 0.0;                     // kg
  double inertia = 0.0;                  // kg·m²
  ContactModel model = ContactModel::Linear;
  double kn = 0.0, ks = 0.0;        // N/m, linear
  double shear = 0.0, poiss = 0.0;  // Pa, Hertz
  double fric = 0.0;                // 0: a contact's shear spring slips at zero force
  double damp = 0.0;                // local damping α
};

enum class BondKind { Contact, Elastic };

/// An intact bond between particles a and b (indices into PackInput::particles). A contact
/// bond keeps the contact's springs (normal and shear) even apart; an elastic bond adds its
/// own springs k̄_nA, k̄_sA (N/m) and bending k̄_nI (N·m/rad) (PHYSICS §7, §8).
struct PackBond {
  std::size_t a = 0, b = 0;
  BondKind kind = BondKind::Contact;
  double knA = 0.0, ksA = 0.0, knI = 0.0;
};

/// A wall segment as it stands when the run starts.
struct PackWall {
  double x1 = 0.0, y1 = 0.0, x2 = 0.0, y2 = 0.0; // m
  double kn = 0.0, ks = 0.0;                      // N/m (ignored by Hertz, PHYSICS §5.2)
  double fric = 0.0;
};

struct PackInput {
  std::vector<PackParticle> particles;
  std::vector<PackBond> bonds;
  std::vector<PackWall> walls;
  HertzWallMode hertzWall = HertzWallMode::A;
};

struct PackEstimate {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double critical = kInf;     // s: kPackFactor · min over particles of pfcStep·damping
  double safeStep = kInf;     // s: kGuaranteedFactor · the same
  double pfcStep = kInf;      // s, undamped, of the limiting particle
  double dampingFactor = 1.0; // localDampingFactor of the limiting particle
  std::size_t particle = 0;   // index of the limiting particle
  StepLimit limit = StepLimit::None;
  int contacts = 0;           // touching particles and walls of the limiting particle
  int bonds = 0;              // its intact bonds
  double maxOverlapRatio = 0.0; // its largest contact overlap / its radius
  double kTran = 0.0;         // N/m, its sum
  double kRot = 0.0;          // N·m/rad
  std::size_t pairContacts = 0; // touching particle pairs in the pack
  std::size_t wallContacts = 0; // touching particle-wall pairs
};

/// The springs one contact adds to each of its two particles (one source for estimatePack
/// and the engine's running estimate, World::stiffnessSums).
struct ContactSprings {
  double kn = 0.0, ks = 0.0; // N/m
  double bend = 0.0;         // N·m/rad: an elastic bond's k̄_nI
};

/// Ball-ball contact at u = R_a + R_b − d (u ≤ 0: apart, held only by a bond): Hertz
/// tangent normal stiffness 1.5·hn·√U and Mindlin shear stiffness at the force hn·U^{3/2}
/// when both are Hertz, else linear k_n, k_s in series; the shear spring counts only where
/// friction (both sides) or a contact bond makes it carry force; a contact bond keeps the
/// contact springs at its separation |u|; an elastic bond adds its own springs.
ContactSprings ballBallSprings(const PackParticle& a, const PackParticle& b, double u,
                               const PackBond* bond);

/// Ball-wall contact at overlap u > 0 (a Hertz ball by its own G, ν and the wall mode).
ContactSprings ballWallSprings(const PackParticle& p, const PackWall& w, double u,
                               HertzWallMode mode);

/// Sums every contact's springs (ballBallSprings, ballWallSprings) into its particles, with
/// the lever arm R − U/2 as in the engine; bonds whose particles do not touch count too.
PackEstimate estimatePack(const PackInput& pack);

/// The stricter of the a-priori scene estimate and the pack's: when the pack limits, the
/// result carries its steps and a reason naming the particle ("a 60 m Hertz disk of the
/// starting pack at (x, y) m: ...").
SceneEstimate withPack(const SceneEstimate& prior, const PackEstimate& pack,
                       const PackInput& input, MassConvention mass);

} // namespace vbox::stability
